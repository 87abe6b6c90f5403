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

/// A linear constraint on two joint rates, as a coupling of a real hand makes:
/// `θ̇_to = ratio · θ̇_from`. Joints are `(finger, joint)`, from 0, palm to tip.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateConstraint {
    /// The driving joint.
    pub from: (usize, usize),
    /// The driven joint.
    pub to: (usize, usize),
    /// `to`'s rate over `from`'s.
    pub ratio: f64,
}

impl RateConstraint {
    /// Whether both its joints are of one finger.
    pub fn within_a_finger(&self) -> bool {
        self.from.0 == self.to.0
    }
}

/// The closure matrix of `instance` with one more row a constraint (`θ̇_to − ratio·θ̇_from =
/// 0`, scaled to unit length), and where its unknowns are. The constraints' joints must exist.
pub fn constrained_closure_matrix(
    instance: &Instance,
    constraints: &[RateConstraint],
) -> (DMatrix<f64>, Layout) {
    let (base, layout) = closure_matrix(instance);
    let rows = base.nrows();
    let mut a = base.resize_vertically(rows + constraints.len(), 0.0);
    for (k, c) in constraints.iter().enumerate() {
        let norm = (1.0 + c.ratio * c.ratio).sqrt();
        a[(rows + k, layout.fingers[c.to.0].0 + c.to.1)] += 1.0 / norm;
        a[(rows + k, layout.fingers[c.from.0].0 + c.from.1)] -= c.ratio / norm;
    }
    (a, layout)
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
