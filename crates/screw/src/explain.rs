//! Disagreements between Grübler's count and the generic geometry, in words.

use handsynth_synthesis::{Finger, Space};

use crate::check::GenericReport;

fn ways(n: u32) -> &'static str {
    if n == 1 { "way" } else { "ways" }
}

/// An integer with a true minus sign, as the rest of the text writes it.
fn signed(value: i64) -> String {
    if value < 0 {
        format!("−{}", value.unsigned_abs())
    } else {
        value.to_string()
    }
}

/// One sentence a disagreement, most telling first: fingers that move on their own, the
/// object held back (and by which finger), redundant constraints, trials that differ.
pub(crate) fn reasons(space: Space, fingers: &[Finger], r: &GenericReport) -> Vec<String> {
    let lambda = space.lambda() as i64;
    let f_count = r.grubler;
    let f_text = signed(f_count);
    let mut out = Vec::new();
    if !r.consistent {
        let seen: Vec<String> = r
            .trials
            .iter()
            .map(|t| format!("{}/{}/{}", t.total, t.object, t.internal))
            .collect();
        out.push(format!(
            "the trials disagree (total/object/internal: {}): the geometry is not generic",
            seen.join(", ")
        ));
    }
    for (i, (m, f)) in r.fingers.iter().zip(fingers).enumerate() {
        if m.self_motion > 0 {
            let sum = i64::from(f.joints) + i64::from(f.contact_dof);
            let why = if sum > lambda {
                format!(
                    " (N + f = {} + {} = {sum} > λ = {lambda})",
                    f.joints, f.contact_dof
                )
            } else {
                String::new()
            };
            out.push(format!(
                "finger {} moves on its own with the object held: internal mobility {}{why}",
                i + 1,
                m.self_motion
            ));
        }
    }
    if f_count > 0 && i64::from(r.object) < f_count {
        out.push(format!(
            "the object can move only {} {}, not F = {f_count}",
            r.object,
            ways(r.object)
        ));
        if f_count > lambda {
            out.push(format!(
                "no object moves more than λ = {lambda} ways: F > λ counts motions of the fingers"
            ));
        }
        // Only the fingers that hold the object back more than λ itself does.
        let binding = f_count.min(lambda);
        for (i, m) in r.fingers.iter().enumerate() {
            if i64::from(m.object_freedoms) < binding {
                out.push(format!(
                    "finger {} alone lets the object move only {} {} < F = {f_count} (Davies, Eq. 9)",
                    i + 1,
                    m.object_freedoms,
                    ways(m.object_freedoms)
                ));
            }
        }
    }
    let total = i64::from(r.total);
    if total > f_count {
        out.push(format!(
            "the total mobility is {total}, not F = {f_text}: {} of the constraints Grübler counts are redundant",
            total - f_count
        ));
    } else if total < f_count {
        out.push(format!(
            "the total mobility is {total}, less than F = {f_text}"
        ));
    }
    out
}
