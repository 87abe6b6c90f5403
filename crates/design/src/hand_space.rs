//! A hand file whose numbers may be ranges: any number written as the string `"A..B"` is a
//! variable between `A` and `B` (`links = ["0.4..0.8", 0.4]`, `base = [0, "0..0.3"]`), and
//! the optimiser searches the hand files they make.

use handsynth_workspace::{HandError, PlanarHand};
use toml::Value;

use crate::metric::Objective;
use crate::optimize::Space;
use crate::space::DesignError;

/// Where a variable stands in the file: the keys and indices down to it.
#[derive(Debug, Clone, PartialEq)]
enum Step {
    Key(String),
    Index(usize),
}

/// A hand file with ranges, its variables found.
#[derive(Debug, Clone)]
pub struct HandSpace {
    file: Value,
    /// Each variable's name (`finger[2].links[1]`, indices 1-based), path, and bounds.
    variables: Vec<(String, Vec<Step>, f64, f64)>,
}

/// `"A..B"` as two finite numbers, `A ≤ B`.
fn range(text: &str) -> Option<Result<(f64, f64), String>> {
    let (a, b) = text.split_once("..")?;
    let parse = |v: &str| v.trim().parse::<f64>().ok().filter(|x| x.is_finite());
    Some(match (parse(a), parse(b.strip_prefix('=').unwrap_or(b))) {
        (Some(a), Some(b)) if a <= b => Ok((a, b)),
        (Some(a), Some(b)) => Err(format!(
            "\"{text}\": expected the lower bound first ({a} > {b})"
        )),
        _ => Err(format!("\"{text}\": expected a range of two numbers, A..B")),
    })
}

fn find(
    value: &Value,
    path: &mut Vec<Step>,
    name: &str,
    out: &mut Vec<(String, Vec<Step>, f64, f64)>,
) -> Result<(), String> {
    match value {
        Value::String(text) => {
            if let Some(r) = range(text) {
                let (lo, hi) = r.map_err(|e| format!("{name}: {e}"))?;
                out.push((name.to_owned(), path.clone(), lo, hi));
            }
        }
        Value::Array(items) => {
            for (k, item) in items.iter().enumerate() {
                path.push(Step::Index(k));
                find(item, path, &format!("{name}[{}]", k + 1), out)?;
                path.pop();
            }
        }
        Value::Table(table) => {
            for (key, item) in table {
                path.push(Step::Key(key.clone()));
                let inner = if name.is_empty() {
                    key.clone()
                } else {
                    format!("{name}.{key}")
                };
                find(item, path, &inner, out)?;
                path.pop();
            }
        }
        _ => {}
    }
    Ok(())
}

impl HandSpace {
    /// The hand file `text`, its ranges the variables; refused if it is not TOML, a range is
    /// malformed, nothing varies, or the hand at the ranges' lower ends is not a valid hand
    /// (the file's own message).
    pub fn parse(text: &str) -> Result<HandSpace, DesignError> {
        let file: Value = toml::from_str::<toml::Table>(text)
            .map(Value::Table)
            .map_err(|e| {
                DesignError::Objective(format!("the hand file is not TOML: {}", e.message()))
            })?;
        let mut variables = Vec::new();
        find(&file, &mut Vec::new(), "", &mut variables).map_err(DesignError::Objective)?;
        if variables.is_empty() {
            return Err(DesignError::Objective(
                "the hand file has no range: write a number as \"A..B\" (a string) to make it a variable"
                    .to_owned(),
            ));
        }
        let space = HandSpace { file, variables };
        for corner in [0.0, 1.0] {
            let x = vec![corner; space.variables.len()];
            space.hand(&x).map_err(|e| {
                DesignError::Objective(format!(
                    "at the ranges' {} ends: {e}",
                    if corner == 0.0 { "lower" } else { "upper" }
                ))
            })?;
        }
        Ok(space)
    }

    /// The variables: name, lower and upper bound.
    pub fn variables(&self) -> Vec<(String, f64, f64)> {
        self.variables
            .iter()
            .map(|(n, _, lo, hi)| (n.clone(), *lo, *hi))
            .collect()
    }

    /// The file with each variable at the fraction `x[k]` of its range (clamped), as TOML.
    pub fn toml(&self, x: &[f64]) -> String {
        let mut file = self.file.clone();
        for ((_, path, lo, hi), &t) in self.variables.iter().zip(x) {
            let v = lo + t.clamp(0.0, 1.0) * (hi - lo);
            let mut at = &mut file;
            for step in path {
                at = match (step, at) {
                    (Step::Key(k), Value::Table(t)) => t.get_mut(k).expect("the path was found"),
                    (Step::Index(i), Value::Array(a)) => &mut a[*i],
                    _ => unreachable!("a path follows the file it was found in"),
                };
            }
            *at = Value::Float(v);
        }
        toml::to_string(&file).unwrap_or_default()
    }

    /// The hand at `x`.
    pub fn hand(&self, x: &[f64]) -> Result<PlanarHand, HandError> {
        PlanarHand::from_toml(&self.toml(x))
    }
}

impl Space for HandSpace {
    fn ranges(&self) -> Vec<(f64, f64)> {
        self.variables.iter().map(|v| (v.2, v.3)).collect()
    }

    fn value(&self, objective: &Objective, x: &[f64]) -> f64 {
        self.hand(x).map_or(0.0, |hand| objective.value_of(&hand))
    }
}
