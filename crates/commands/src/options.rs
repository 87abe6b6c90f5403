//! The options of every command, described once: their names (the command line's long options
//! without the dashes, the web's query parameters, Python's keyword arguments with underscores),
//! the kind of value each takes, its help and its default. The web's query parser ([`Query`]),
//! the OpenAPI document and the test that holds the command line to the same list read them
//! from here.

use crate::error::{Error, Result, bad, bad_value};

/// The kind of value an option takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueKind {
    /// A switch: present or not (`true`/`false` on the web).
    Flag,
    /// A non-negative integer.
    Count,
    /// `N` or `A..B`, non-negative integers.
    Range,
    /// Comma-separated non-negative integers.
    List,
    /// An integer from 0 to 2⁶⁴ − 1.
    Seed,
    /// A finite non-negative length.
    Length,
    /// Comma-separated lengths.
    Lengths,
    /// `A..B`, two lengths.
    LengthRange,
    /// A length, or `A..B`: fixed, or a variable between two lengths.
    Dimension,
    /// Comma-separated lengths or `A..B` ranges.
    Dimensions,
    /// An angle in degrees.
    Angle,
    /// Comma-separated angles in degrees.
    Angles,
    /// `A..B`, two angles in degrees.
    AngleRange,
    /// Comma-separated `A..B` ranges of angles in degrees.
    AngleRanges,
    /// A name (a contact type of Table 1).
    Name,
    /// One of a fixed set of words.
    Choice(&'static [&'static str]),
}

/// One option of a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OptionSpec {
    /// The long option without its dashes: `base-side`.
    pub name: &'static str,
    /// What it takes.
    pub kind: ValueKind,
    /// One line of help.
    pub help: &'static str,
    /// Its default, as text, where it has one.
    pub default: Option<&'static str>,
    /// A value for the OpenAPI document's example. The examples of one command, taken together
    /// (with the defaults), make a request it answers (a test holds them to that).
    pub example: Option<&'static str>,
}

impl OptionSpec {
    pub(crate) const fn new(name: &'static str, kind: ValueKind, help: &'static str) -> OptionSpec {
        OptionSpec {
            name,
            kind,
            help,
            default: None,
            example: None,
        }
    }

    pub(crate) const fn with_example(self, example: &'static str) -> OptionSpec {
        OptionSpec {
            example: Some(example),
            ..self
        }
    }

    pub(crate) const fn with_default(self, default: &'static str) -> OptionSpec {
        OptionSpec {
            default: Some(default),
            ..self
        }
    }
}

/// A command of the layer: its name, what it does, and its options.
#[derive(Debug, Clone, Copy)]
pub struct CommandSpec {
    /// The subcommand's name: `paper-check`.
    pub name: &'static str,
    /// One line on what it answers.
    pub about: &'static str,
    /// Its options, in groups (a group is shared by several commands).
    pub groups: &'static [&'static [OptionSpec]],
    /// Whether it takes a hand file (the command line's `--hand FILE`; the web's POST body).
    pub takes_hand: bool,
    /// Whether its answer has a picture ([`crate::Answer::svg`]).
    pub draws: bool,
    /// Whether its answer has a data table of its own ([`crate::Answer::table_csv`]).
    pub tabulates: bool,
}

impl CommandSpec {
    /// Every option, in order.
    pub fn options(&self) -> impl Iterator<Item = &'static OptionSpec> + '_ {
        self.groups.iter().flat_map(|g| g.iter())
    }

    /// The option called `name`.
    pub fn option(&self, name: &str) -> Option<&'static OptionSpec> {
        self.options().find(|o| o.name == name)
    }
}

/// A query against one command: `name=value` pairs, each naming one of its options at most once.
#[derive(Debug)]
pub struct Query<'a> {
    command: &'static CommandSpec,
    pairs: &'a [(String, String)],
}

impl<'a> Query<'a> {
    /// The pairs for `command`, refused if one names no option of it or names one twice.
    pub fn new(command: &'static CommandSpec, pairs: &'a [(String, String)]) -> Result<Query<'a>> {
        for (i, (name, _)) in pairs.iter().enumerate() {
            if command.option(name).is_none() {
                let known: Vec<&str> = command.options().map(|o| o.name).collect();
                let expected = if known.is_empty() {
                    format!("'{}' takes no options", command.name)
                } else {
                    format!("expected one of {}", known.join(", "))
                };
                return Err(bad(format!(
                    "unknown option '{name}' for '{}': {expected}",
                    command.name
                )));
            }
            if pairs[..i].iter().any(|(n, _)| n == name) {
                return Err(bad(format!(
                    "the option '--{name}' was given more than once"
                )));
            }
        }
        Ok(Query { command, pairs })
    }

    fn raw(&self, name: &str) -> Option<&'a str> {
        debug_assert!(
            self.command.option(name).is_some(),
            "'{name}' is not an option of '{}'",
            self.command.name
        );
        self.pairs
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    /// Whether `name` was given.
    pub(crate) fn has(&self, name: &str) -> bool {
        self.raw(name).is_some()
    }

    /// The value of `name` parsed by `parse`, if given; a bad value is refused in the command
    /// line's wording.
    pub(crate) fn value<T>(
        &self,
        name: &str,
        parse: impl Fn(&str) -> Result<T, String>,
    ) -> Result<Option<T>> {
        self.raw(name)
            .map(|text| parse(text).map_err(|why| bad_value(&format!("--{name}"), text, why)))
            .transpose()
    }

    /// The value of `name`, or its default's.
    pub(crate) fn value_or<T>(
        &self,
        name: &str,
        parse: impl Fn(&str) -> Result<T, String> + Copy,
    ) -> Result<T> {
        match self.value(name, parse)? {
            Some(v) => Ok(v),
            None => {
                let default = self
                    .command
                    .option(name)
                    .and_then(|o| o.default)
                    .ok_or_else(|| Error::Internal(format!("'--{name}' has no default")))?;
                parse(default)
                    .map_err(|why| Error::Internal(format!("the default of '--{name}': {why}")))
            }
        }
    }

    /// The value of `name`, which must be given.
    pub(crate) fn required<T>(
        &self,
        name: &str,
        parse: impl Fn(&str) -> Result<T, String>,
    ) -> Result<T> {
        self.value(name, parse)?.ok_or_else(|| {
            bad(format!(
                "the following required arguments were not provided: --{name}"
            ))
        })
    }

    /// A switch: `true`, `1`, `on` or nothing turn it on; `false`, `0`, `off` leave it off.
    pub(crate) fn flag(&self, name: &str) -> Result<bool> {
        match self.raw(name) {
            None | Some("false" | "0" | "off") => Ok(false),
            Some("" | "true" | "1" | "on") => Ok(true),
            Some(other) => Err(bad_value(
                &format!("--{name}"),
                other,
                "expected true or false",
            )),
        }
    }

    /// Refuses `a` and `b` together, in the command line's wording.
    pub(crate) fn conflict(&self, a: &str, b: &str) -> Result<()> {
        if self.has(a) && self.has(b) {
            return Err(bad(format!(
                "the argument '--{a}' cannot be used with '--{b}'"
            )));
        }
        Ok(())
    }
}
