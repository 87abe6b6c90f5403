//! The loop-closure velocity equations of an instance, as one matrix.
//!
//! For every finger `i`: `Σ_j θ̇_ij ξ_ij + Σ_k ċ_ik c_ik − t = 0` (joint twists, then the
//! contact's free twists, make the object's twist `t`). The unknowns are ordered finger by
//! finger — its joint rates, then its contact rates — and `t` last; finger `i` owns rows
//! `λi .. λ(i+1)`. The matrix is `λn × (ΣN + Σf + λ)`.

use nalgebra::DMatrix;

use crate::instance::Instance;

/// Where each finger's unknowns sit among the columns.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Layout {
    /// λ.
    pub lambda: usize,
    /// Per finger, its first column and its number of columns (`N_i + f_i`).
    pub fingers: Vec<(usize, usize)>,
    /// The first of the λ object-twist columns.
    pub object: usize,
}

impl Layout {
    /// Columns of the whole matrix.
    pub fn unknowns(&self) -> usize {
        self.object + self.lambda
    }
}

/// The columns an instance of `fingers` would need, without building it: `Σ(N + f) + λ`.
pub fn unknowns(lambda: usize, joints_and_freedoms: impl Iterator<Item = usize>) -> usize {
    joints_and_freedoms.sum::<usize>() + lambda
}

/// The closure matrix of `instance` and where its unknowns are.
pub fn closure_matrix(instance: &Instance) -> (DMatrix<f64>, Layout) {
    let lambda = instance.space.lambda() as usize;
    let mut fingers = Vec::with_capacity(instance.fingers.len());
    let mut col = 0;
    for f in &instance.fingers {
        let width = f.joints.len() + f.contact.len();
        fingers.push((col, width));
        col += width;
    }
    let layout = Layout {
        lambda,
        fingers,
        object: col,
    };
    let mut a = DMatrix::zeros(lambda * instance.fingers.len(), layout.unknowns());
    for (i, f) in instance.fingers.iter().enumerate() {
        let (start, _) = layout.fingers[i];
        for (k, twist) in f.joints.iter().chain(&f.contact).enumerate() {
            for (r, &value) in twist.0.iter().enumerate() {
                a[(lambda * i + r, start + k)] = value;
            }
        }
        for r in 0..lambda {
            a[(lambda * i + r, layout.object + r)] = -1.0;
        }
    }
    (a, layout)
}
