//! The options of every command, described once: their names (the command line's long options
//! without the dashes, the web's query parameters, Python's keyword arguments with underscores),
//! the kind of value each takes, its help and its default. The web's query parser ([`Query`]),
//! the OpenAPI document and the test that holds the command line to the same list read them
//! from here.

use crate::error::{Error, Result, bad, bad_value};
use crate::values::{
    parse_angle, parse_angle_range, parse_angle_ranges, parse_angles, parse_choice, parse_count,
    parse_dimension, parse_dimensions, parse_length, parse_length_range, parse_lengths, parse_list,
    parse_range, parse_seed,
};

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

impl ValueKind {
    /// Whether `text` is a value of this kind, by the parser the command line reads it with.
    pub fn check(self, text: &str) -> Result<(), String> {
        match self {
            ValueKind::Flag => parse_flag(text).map(drop),
            ValueKind::Count => parse_count(text).map(drop),
            ValueKind::Range => parse_range(text).map(drop),
            ValueKind::List => parse_list(text).map(drop),
            ValueKind::Seed => parse_seed(text).map(drop),
            ValueKind::Length => parse_length(text).map(drop),
            ValueKind::Lengths => parse_lengths(text).map(drop),
            ValueKind::LengthRange => parse_length_range(text).map(drop),
            ValueKind::Dimension => parse_dimension(text).map(drop),
            ValueKind::Dimensions => parse_dimensions(text).map(drop),
            ValueKind::Angle => parse_angle(text).map(drop),
            ValueKind::Angles => parse_angles(text).map(drop),
            ValueKind::AngleRange => parse_angle_range(text).map(drop),
            ValueKind::AngleRanges => parse_angle_ranges(text).map(drop),
            ValueKind::Name => Ok(()),
            ValueKind::Choice(words) => parse_choice(text, words).map(drop),
        }
    }
}

/// A switch's value on the web and from Python: `true`, `1`, `on` or nothing turn it on;
/// `false`, `0`, `off` leave it off.
fn parse_flag(text: &str) -> Result<bool, String> {
    match text {
        "false" | "0" | "off" => Ok(false),
        "" | "true" | "1" | "on" => Ok(true),
        _ => Err("expected true or false".to_owned()),
    }
}

/// One option of a command.
#[derive(Debug, Clone, Copy)]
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
    /// A check stricter than its kind's (`--trials`: 1 to 1000), as the command line's parser
    /// makes it.
    check: Option<Check>,
}

/// A check of a value's text: why it is refused, if it is.
type Check = fn(&str) -> Result<(), String>;

impl OptionSpec {
    pub(crate) const fn new(name: &'static str, kind: ValueKind, help: &'static str) -> OptionSpec {
        OptionSpec {
            name,
            kind,
            help,
            default: None,
            example: None,
            check: None,
        }
    }

    /// With a check of its own instead of its kind's.
    pub(crate) const fn with_check(self, check: Check) -> OptionSpec {
        OptionSpec {
            check: Some(check),
            ..self
        }
    }

    /// Whether `text` is a value of this option, as the command line's parser checks it while
    /// reading the option (before any check that takes several options).
    pub fn check(&self, text: &str) -> Result<(), String> {
        match self.check {
            Some(check) => check(text),
            None => self.kind.check(text),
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
///
/// It is refused in the order the command line's parser (clap) refuses an argument list, so
/// that the first thing wrong is named alike everywhere: an unknown or repeated option, then
/// each value in the order given ([`OptionSpec::check`]), then options given together that
/// conflict ([`Query::conflict`]), then those missing ([`Query::require`]), and only then what
/// needs several values.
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
        for (name, text) in pairs {
            if let Some(option) = command.option(name) {
                option
                    .check(text)
                    .map_err(|why| bad_value(&format!("--{name}"), text, why))?;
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

    /// Where `name` was given among the pairs.
    fn position(&self, name: &str) -> Option<usize> {
        self.pairs.iter().position(|(n, _)| n == name)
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

    /// The value of `name`, which must be given (see [`Query::require`], which names every
    /// option missing).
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

    /// A switch ([`parse_flag`]); off when not given.
    pub(crate) fn flag(&self, name: &str) -> Result<bool> {
        Ok(self.value(name, parse_flag)?.unwrap_or(false))
    }

    /// Refuses `a` and `b` together, in the command line's wording: the one given first is
    /// named first.
    pub(crate) fn conflict(&self, a: &str, b: &str) -> Result<()> {
        if let (Some(i), Some(j)) = (self.position(a), self.position(b)) {
            let (first, second) = if i < j { (a, b) } else { (b, a) };
            return Err(bad(format!(
                "the argument '--{first}' cannot be used with '--{second}'"
            )));
        }
        Ok(())
    }

    /// Refuses a query without each of `needed`, all those missing named at once in the
    /// command line's wording; an entry `a|b` needs one of `a` and `b`.
    pub(crate) fn require(&self, needed: &[&str]) -> Result<()> {
        let missing: Vec<String> = needed
            .iter()
            .filter(|entry| !entry.split('|').any(|name| self.has(name)))
            .map(|entry| {
                let flags: Vec<String> = entry.split('|').map(|name| format!("--{name}")).collect();
                match flags.as_slice() {
                    [one] => one.clone(),
                    many => format!("<{}>", many.join("|")),
                }
            })
            .collect();
        if missing.is_empty() {
            return Ok(());
        }
        Err(bad(format!(
            "the following required arguments were not provided: {}",
            missing.join(" ")
        )))
    }
}
