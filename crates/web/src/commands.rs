//! The allow-list: which commands and options a request may use, and the bounds on their
//! values, turning a request into the command line that the runner parses
//! (`[command, "--option=value", …, "--format", "json"]`).
//!
//! Values are passed on as they are: the command line's own parser checks them and its message
//! names the bad one. Only what bounds the work is checked here (sizes, counts, grid sides), with
//! a message in the command line's wording.

use crate::Limits;

/// What the web page adds to the command line's own checks on an option's value.
#[derive(Debug, Clone, Copy)]
enum Check {
    /// Passed on as it is.
    Free,
    /// A boolean flag: `true`, `false` or nothing (= `true`).
    Flag,
    /// A count `N` at most the limit; what is not a count is left to the command line.
    AtMost(fn(&Limits) -> u32),
    /// A range `N` or `A..B` whose upper end is at most the limit.
    RangeAtMost(fn(&Limits) -> u32),
    /// A comma-separated list of at most the limit's number of items.
    ItemsAtMost(fn(&Limits) -> u32),
}

/// One option a command accepts on the web.
#[derive(Debug)]
struct Opt {
    name: &'static str,
    check: Check,
}

const fn free(name: &'static str) -> Opt {
    Opt {
        name,
        check: Check::Free,
    }
}

const fn flag(name: &'static str) -> Opt {
    Opt {
        name,
        check: Check::Flag,
    }
}

const fn bounded(name: &'static str, check: Check) -> Opt {
    Opt { name, check }
}

fn fingers(l: &Limits) -> u32 {
    l.max_fingers
}
fn mobility(l: &Limits) -> u32 {
    l.max_mobility
}
fn joints(l: &Limits) -> u32 {
    l.max_joints
}
fn trials(l: &Limits) -> u32 {
    l.max_trials
}
fn grid(l: &Limits) -> u32 {
    l.max_atlas_grid
}
fn profile(l: &Limits) -> u32 {
    l.max_profile
}

/// The options that bound an enumeration (`mobility`, `synthesize`).
const LIMIT_OPTIONS: [Opt; 5] = [
    bounded("mobility", Check::RangeAtMost(mobility)),
    bounded("fingers", Check::RangeAtMost(fingers)),
    bounded("min-joints", Check::AtMost(joints)),
    bounded("max-joints", Check::AtMost(joints)),
    flag("planar"),
];

/// The report's symmetric hand.
const HAND_OPTIONS: [Opt; 3] = [free("base-side"), free("links"), free("grasp-radius")];

/// A command the web offers, its options, and the files it writes for the web.
#[derive(Debug)]
pub(crate) struct CommandSpec {
    /// The subcommand's name.
    pub(crate) name: &'static str,
    /// Its own options.
    options: &'static [&'static [Opt]],
    /// Whether a hand file may be uploaded (`--hand`).
    pub(crate) takes_hand: bool,
    /// The options that must name a file, which the web supplies and discards.
    required_files: &'static [(&'static str, &'static str)],
    /// Whether it draws a picture with `--svg FILE`.
    pub(crate) draws_svg: bool,
}

const MOBILITY_OWN: [Opt; 6] = [
    bounded("joints", Check::ItemsAtMost(fingers)),
    bounded("contact-dof", Check::ItemsAtMost(fingers)),
    free("contact"),
    flag("generic"),
    bounded("trials", Check::AtMost(trials)),
    free("seed"),
];

/// Not `--verify`: its work grows with the number of structures, which only the enumeration
/// knows (up to 100000 screw-theory instances, tens of seconds).
const SYNTHESIZE_OWN: [Opt; 5] = [
    free("contact-dof"),
    free("contact"),
    flag("mixed"),
    flag("count"),
    flag("explain"),
];

const WORKSPACE_OWN: [Opt; 2] = [free("phi"), free("phi-range")];
const CRITERIA_OWN: [Opt; 2] = [free("base-side"), free("links")];
const CHART_OWN: [Opt; 4] = [free("base-side"), free("links"), free("x"), free("phis")];
const ORIENTATION_OWN: [Opt; 1] = [bounded("profile", Check::AtMost(profile))];
const ATLAS_OWN: [Opt; 7] = [
    free("base-side"),
    free("grasp-radius"),
    free("l1"),
    free("l2"),
    bounded("grid", Check::AtMost(grid)),
    free("metric"),
    free("phi"),
];

/// Every command the web offers. `report` writes a folder and `serve` is this server: neither
/// is here.
const COMMANDS: [CommandSpec; 9] = [
    CommandSpec {
        name: "contacts",
        options: &[],
        takes_hand: false,
        required_files: &[],
        draws_svg: false,
    },
    CommandSpec {
        name: "mobility",
        options: &[&MOBILITY_OWN, &LIMIT_OPTIONS],
        takes_hand: false,
        required_files: &[],
        draws_svg: false,
    },
    CommandSpec {
        name: "synthesize",
        options: &[&SYNTHESIZE_OWN, &LIMIT_OPTIONS],
        takes_hand: false,
        required_files: &[],
        draws_svg: false,
    },
    CommandSpec {
        name: "paper-check",
        options: &[],
        takes_hand: false,
        required_files: &[],
        draws_svg: false,
    },
    CommandSpec {
        name: "workspace",
        options: &[&HAND_OPTIONS, &WORKSPACE_OWN],
        takes_hand: true,
        required_files: &[],
        draws_svg: true,
    },
    CommandSpec {
        name: "criteria",
        options: &[&CRITERIA_OWN],
        takes_hand: false,
        required_files: &[],
        draws_svg: false,
    },
    CommandSpec {
        name: "chart",
        options: &[&CHART_OWN],
        takes_hand: false,
        required_files: &[],
        draws_svg: true,
    },
    CommandSpec {
        name: "orientation",
        options: &[&HAND_OPTIONS, &ORIENTATION_OWN],
        takes_hand: true,
        required_files: &[],
        draws_svg: true,
    },
    CommandSpec {
        name: "atlas",
        options: &[&ATLAS_OWN],
        takes_hand: false,
        required_files: &[("csv", "atlas.csv")],
        draws_svg: true,
    },
];

/// The command called `name`.
pub(crate) fn find(name: &str) -> Result<&'static CommandSpec, String> {
    COMMANDS.iter().find(|c| c.name == name).ok_or_else(|| {
        let names: Vec<&str> = COMMANDS.iter().map(|c| c.name).collect();
        format!(
            "unknown command '{name}': expected one of {}",
            names.join(", ")
        )
    })
}

impl CommandSpec {
    fn option(&self, name: &str) -> Option<&'static Opt> {
        self.options
            .iter()
            .flat_map(|o| o.iter())
            .find(|o| o.name == name)
    }

    fn option_names(&self) -> Vec<&'static str> {
        self.options
            .iter()
            .flat_map(|o| o.iter())
            .map(|o| o.name)
            .collect()
    }

    /// The file this command writes for `--NAME`, if the web must supply one.
    pub(crate) fn required_files(&self) -> &'static [(&'static str, &'static str)] {
        self.required_files
    }

    /// The command line for the query `pairs`: `[command, "--name=value", …]` (no `--format`,
    /// no files), or the one-line reason it is refused.
    pub(crate) fn argv(
        &self,
        pairs: &[(String, String)],
        limits: &Limits,
    ) -> Result<Vec<String>, String> {
        let mut argv = vec![self.name.to_owned()];
        let mut seen: Vec<&str> = Vec::new();
        for (name, value) in pairs {
            let Some(opt) = self.option(name) else {
                let known = self.option_names();
                let expected = if known.is_empty() {
                    format!("'{}' takes no options", self.name)
                } else {
                    format!("expected one of {}", known.join(", "))
                };
                let hint = if name == "hand" && self.takes_hand {
                    " (upload a hand file with POST, its TOML as the request body)"
                } else {
                    ""
                };
                return Err(format!(
                    "unknown option '{name}' for '{}'{hint}: {expected}",
                    self.name
                ));
            };
            if seen.contains(&opt.name) {
                return Err(format!("the option '--{name}' was given more than once"));
            }
            seen.push(opt.name);
            if value.len() > limits.max_value_bytes {
                return Err(format!(
                    "invalid value for '--{name}': longer than {} bytes",
                    limits.max_value_bytes
                ));
            }
            match opt.check {
                Check::Flag => match value.as_str() {
                    "" | "true" | "1" | "on" => argv.push(format!("--{name}")),
                    "false" | "0" | "off" => {}
                    other => {
                        return Err(format!(
                            "invalid value '{other}' for '--{name}': expected true or false"
                        ));
                    }
                },
                check => {
                    bound(name, value, check, limits)?;
                    argv.push(format!("--{name}={value}"));
                }
            }
        }
        Ok(argv)
    }
}

/// Checks the web's bound on `value` (see [`Check`]).
fn bound(name: &str, value: &str, check: Check, limits: &Limits) -> Result<(), String> {
    let too_large = |limit: u32, what: &str| {
        Err(format!(
            "invalid value '{value}' for '--{name}': the web page allows {what} {limit} (the command line allows more)"
        ))
    };
    match check {
        Check::Free | Check::Flag => Ok(()),
        Check::AtMost(limit) => match value.trim().parse::<u64>() {
            Ok(v) if v > u64::from(limit(limits)) => too_large(limit(limits), "at most"),
            _ => Ok(()),
        },
        Check::RangeAtMost(limit) => {
            let upper = value.rsplit("..").next().unwrap_or(value);
            let upper = upper.strip_prefix('=').unwrap_or(upper);
            match upper.trim().parse::<u64>() {
                Ok(v) if v > u64::from(limit(limits)) => {
                    too_large(limit(limits), "an upper end of at most")
                }
                _ => Ok(()),
            }
        }
        Check::ItemsAtMost(limit) => {
            let items = value.split(',').count();
            if items > limit(limits) as usize {
                too_large(limit(limits), "at most")
                    .map_err(|e: String| format!("{e} (one value a finger)"))
            } else {
                Ok(())
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pairs(list: &[(&str, &str)]) -> Vec<(String, String)> {
        list.iter()
            .map(|(n, v)| ((*n).to_owned(), (*v).to_owned()))
            .collect()
    }

    #[test]
    fn a_query_becomes_the_command_line() {
        let spec = find("workspace").expect("offered");
        let argv = spec
            .argv(
                &pairs(&[("base-side", "1"), ("links", "0.6,0.4"), ("phi", "-20")]),
                &Limits::default(),
            )
            .expect("allowed");
        assert_eq!(
            argv,
            ["workspace", "--base-side=1", "--links=0.6,0.4", "--phi=-20"]
        );
    }

    #[test]
    fn flags_take_true_or_false() {
        let spec = find("synthesize").expect("offered");
        let limits = Limits::default();
        let argv = |list: &[(&str, &str)]| spec.argv(&pairs(list), &limits);
        assert_eq!(
            argv(&[("planar", "true"), ("mixed", "false")]),
            Ok(vec!["synthesize".to_owned(), "--planar".to_owned()])
        );
        assert_eq!(
            argv(&[("planar", "")]),
            Ok(vec!["synthesize".to_owned(), "--planar".to_owned()])
        );
        let refused = argv(&[("planar", "yes")]).expect_err("refused");
        assert!(refused.contains("'yes' for '--planar'"), "{refused}");
    }

    #[test]
    fn unknown_repeated_and_oversized_are_refused() {
        let limits = Limits::default();
        assert!(find("serve").is_err());
        assert!(find("report").is_err());
        let ws = find("workspace").expect("offered");
        let e = ws
            .argv(&pairs(&[("svg", "/etc/x")]), &limits)
            .expect_err("refused");
        assert!(e.contains("unknown option 'svg'"), "{e}");
        let e = ws
            .argv(&pairs(&[("format", "text")]), &limits)
            .expect_err("refused");
        assert!(e.contains("unknown option 'format'"), "{e}");
        let e = ws
            .argv(&pairs(&[("phi", "1"), ("phi", "2")]), &limits)
            .expect_err("refused");
        assert!(e.contains("more than once"), "{e}");
        let atlas = find("atlas").expect("offered");
        let e = atlas
            .argv(&pairs(&[("grid", "41")]), &limits)
            .expect_err("refused");
        assert!(e.contains("'41' for '--grid'"), "{e}");
        assert!(atlas.argv(&pairs(&[("grid", "40")]), &limits).is_ok());
        let synth = find("synthesize").expect("offered");
        let e = synth
            .argv(&pairs(&[("fingers", "3..9")]), &limits)
            .expect_err("refused");
        assert!(e.contains("'3..9' for '--fingers'"), "{e}");
        let mob = find("mobility").expect("offered");
        let e = mob
            .argv(&pairs(&[("joints", "1,1,1,1,1,1,1,1,1")]), &limits)
            .expect_err("refused");
        assert!(e.contains("'--joints'"), "{e}");
    }
}
