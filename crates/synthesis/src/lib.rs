//! Structural synthesis of multi-fingered hands, after *Structural Synthesis and Geometry
//! Analysis for Multi-Finger Hands* (NSC 89-2212-E-002-015, National Taiwan University, 2000;
//! journal version Lee & Tsai, ASME J. Mech. Des., 2002) — "the report" below.
//!
//! A hand holding an object is a closed chain: base, object, and per finger `i` a serial chain
//! of `N_i` one-DOF joints ending in a contact that leaves `f_i` relative freedoms. Integers
//! only, no I/O.
//!
//! # Map
//!
//! | task | items |
//! |---|---|
//! | contact geometry (Table 1) | [`ContactType`], [`Space`] |
//! | mobility by Grübler's formula (Eq. 1–2) | [`Finger`], [`mobility()`], [`uniform_joint_total`] |
//! | the constraint conditions (Eq. 3–6c, 9), each with its data | [`Limits`], [`assess`] → [`Assessment`] of [`Check`]s; [`is_admissible`], [`davies_holds`] |
//! | enumeration (Tables 2–4 and beyond) | [`Query`], [`enumerate()`], [`for_each_structure`], [`count`] |
//! | the admissible set in closed form | [`closed_form()`], [`uniform_cell_count`], [`explanation`] — the theorem is in [`closed_form`](mod@closed_form) |
//! | the report's printed tables and their check | [`paper`] |
//! | bad input | [`Error`] |
//!
//! # Example
//!
//! ```
//! use handsynth_synthesis::{enumerate, Query, Space};
//!
//! // The report's Table 4, recomputed: 3 ≤ F ≤ 6, 3 ≤ n ≤ 6, spatial, uniform contacts.
//! let table4 = enumerate(&Query::report(Space::Spatial)).unwrap();
//! assert_eq!(table4[0].joints(), [3, 6, 6]);
//! ```

pub mod admissibility;
pub mod closed_form;
pub mod contact;
pub mod enumerate;
mod error;
pub mod mobility;
pub mod paper;
pub mod range;

pub use admissibility::{
    Assessment, Check, Condition, Limits, assess, davies_holds, davies_holds_all_subsets,
    is_admissible,
};
pub use closed_form::{closed_form, explanation, uniform_cell_count};
pub use contact::{ContactType, Space};
pub use enumerate::{
    CellCount, Query, SearchStats, Structure, count, enumerate, for_each_structure,
    for_each_structure_within,
};
pub use error::Error;
pub use mobility::{Finger, mobility, uniform_joint_total};
pub use range::IntRange;
