//! Every command's JSON answer against its schema ([`handsynth_commands::answer_schema`], the
//! schema `/api/openapi.json` declares for it): examples of every command (and of every shape
//! of answer: the workspace at one orientation and over a range, empty and not, `synthesize`
//! with and without `--count`, `mobility` with the generic check, failing conditions) run
//! through [`handsynth_commands::run`], serialised and validated.
//!
//! The validator below knows the JSON-Schema keywords utoipa writes and refuses any other, so a
//! schema it cannot judge fails the test instead of passing it. It is stricter than JSON Schema
//! in one way: every property an answer has must be declared (JSON Schema allows undeclared
//! ones unless told otherwise), so that a field added to an answer without its schema fails.

use std::collections::BTreeSet;

use handsynth_commands::{
    Answer, COMMANDS, Format, Request, answer_components, answer_schema, command, run,
};
use serde_json::{Map, Value};

/// Validates values against schemas whose `$ref`s point into `components`.
struct Validator {
    components: Map<String, Value>,
}

/// The keywords that only describe: they constrain nothing a JSON value could break.
const ANNOTATIONS: [&str; 4] = ["description", "format", "title", "example"];

impl Validator {
    fn new() -> Validator {
        let components = serde_json::to_value(answer_components()).expect("JSON");
        let Value::Object(components) = components else {
            panic!("the components are not an object: {components}");
        };
        Validator { components }
    }

    fn resolve<'a>(&'a self, reference: &str) -> &'a Value {
        let name = reference
            .strip_prefix("#/components/schemas/")
            .unwrap_or_else(|| panic!("a reference outside the components: {reference}"));
        self.components
            .get(name)
            .unwrap_or_else(|| panic!("{reference} is not among the components"))
    }

    /// The errors of `value` against `schema`, at `path`. `strict`: also every property of an
    /// object `value` must be declared by `schema` (off inside `allOf`, `oneOf` and `$ref`,
    /// whose schema only declares part of the object: the caller checks the whole).
    fn errors(&self, schema: &Value, value: &Value, path: &str, strict: bool) -> Vec<String> {
        let mut errors = Vec::new();
        let Value::Object(schema) = schema else {
            return vec![format!("{path}: the schema is not an object: {schema}")];
        };
        if strict && let Value::Object(object) = value {
            let declared = self.declared(&Value::Object(schema.clone()), value);
            for key in object.keys().filter(|k| !declared.contains(*k)) {
                errors.push(format!("{path}: property '{key}' is not declared"));
            }
        }
        for (keyword, argument) in schema {
            match keyword.as_str() {
                k if ANNOTATIONS.contains(&k) => {}
                "$ref" => {
                    let target = self.resolve(argument.as_str().expect("a string $ref"));
                    errors.extend(self.errors(target, value, path, false));
                }
                "type" => {
                    let types: Vec<&str> = match argument {
                        Value::String(t) => vec![t.as_str()],
                        Value::Array(ts) => ts.iter().filter_map(Value::as_str).collect(),
                        _ => panic!("{path}: a type that is neither a string nor a list"),
                    };
                    if !types.iter().any(|t| is_of_type(value, t)) {
                        errors.push(format!("{path}: {value} is not of type {types:?}"));
                    }
                }
                "enum" => {
                    let words = argument.as_array().expect("an enum list");
                    if !words.contains(value) {
                        errors.push(format!("{path}: {value} is not one of {argument}"));
                    }
                }
                "properties" => {
                    if let Value::Object(object) = value {
                        for (key, property) in argument.as_object().expect("properties") {
                            if let Some(v) = object.get(key) {
                                errors.extend(self.errors(
                                    property,
                                    v,
                                    &format!("{path}.{key}"),
                                    true,
                                ));
                            }
                        }
                    }
                }
                "required" => {
                    if let Value::Object(object) = value {
                        for key in argument.as_array().expect("a required list") {
                            let key = key.as_str().expect("a property name");
                            if !object.contains_key(key) {
                                errors.push(format!("{path}: required property '{key}' missing"));
                            }
                        }
                    }
                }
                "items" => {
                    if let Value::Array(items) = value {
                        for (i, item) in items.iter().enumerate() {
                            errors.extend(self.errors(
                                argument,
                                item,
                                &format!("{path}[{i}]"),
                                true,
                            ));
                        }
                    }
                }
                "minItems" | "maxItems" => {
                    if let Value::Array(items) = value {
                        let bound = argument.as_u64().expect("a count") as usize;
                        let fails = if keyword == "minItems" {
                            items.len() < bound
                        } else {
                            items.len() > bound
                        };
                        if fails {
                            errors.push(format!(
                                "{path}: {} items breaks {keyword} {bound}",
                                items.len()
                            ));
                        }
                    }
                }
                "minimum" => {
                    if let (Some(v), Some(min)) = (value.as_f64(), argument.as_f64())
                        && v < min
                    {
                        errors.push(format!("{path}: {v} is below the minimum {min}"));
                    }
                }
                "allOf" => {
                    for branch in argument.as_array().expect("an allOf list") {
                        errors.extend(self.errors(branch, value, path, false));
                    }
                }
                "oneOf" => {
                    let branches = argument.as_array().expect("a oneOf list");
                    let matching = branches
                        .iter()
                        .filter(|b| self.errors(b, value, path, false).is_empty())
                        .count();
                    if matching != 1 {
                        errors.push(format!(
                            "{path}: {value} matches {matching} of the {} branches of a oneOf, not exactly one",
                            branches.len()
                        ));
                    }
                }
                other => panic!("{path}: the test's validator does not know the keyword '{other}'"),
            }
        }
        errors
    }

    /// The properties `schema` declares for the object `value`: its own, those of what it
    /// refers to, of every `allOf` branch, and of the `oneOf` branches `value` matches.
    fn declared(&self, schema: &Value, value: &Value) -> BTreeSet<String> {
        let mut names = BTreeSet::new();
        if let Some(reference) = schema.get("$ref").and_then(Value::as_str) {
            names.extend(self.declared(self.resolve(reference), value));
        }
        if let Some(properties) = schema.get("properties").and_then(Value::as_object) {
            names.extend(properties.keys().cloned());
        }
        for branch in schema
            .get("allOf")
            .and_then(Value::as_array)
            .into_iter()
            .flatten()
        {
            names.extend(self.declared(branch, value));
        }
        for branch in schema
            .get("oneOf")
            .and_then(Value::as_array)
            .into_iter()
            .flatten()
        {
            if self.errors(branch, value, "", false).is_empty() {
                names.extend(self.declared(branch, value));
            }
        }
        names
    }
}

fn is_of_type(value: &Value, t: &str) -> bool {
    match t {
        "null" => value.is_null(),
        "boolean" => value.is_boolean(),
        "string" => value.is_string(),
        "array" => value.is_array(),
        "object" => value.is_object(),
        "number" => value.is_number(),
        "integer" => value.is_i64() || value.is_u64(),
        other => panic!("unknown type '{other}'"),
    }
}

/// An example request of each command, and of the different shapes of answer.
const EXAMPLES: &[(&str, &[(&str, &str)])] = &[
    ("contacts", &[]),
    ("hands", &[]),
    ("mobility", &[("joints", "2,2,2"), ("contact-dof", "3")]),
    ("mobility", &[("model", "barrett-bh8"), ("generic", "true")]),
    ("mobility", &[("model", "shadow")]),
    (
        "mobility",
        &[
            ("joints", "1,1,6"),
            ("contact-dof", "3"),
            ("generic", "true"),
        ],
    ),
    (
        "mobility",
        &[
            ("joints", "0,3,3,3"),
            ("contact", "point-friction"),
            ("planar", "true"),
        ],
    ),
    ("synthesize", &[("mobility", "3"), ("fingers", "3")]),
    (
        "synthesize",
        &[("count", "true"), ("explain", "true"), ("contact-dof", "3")],
    ),
    ("paper-check", &[]),
    (
        "workspace",
        &[
            ("base-side", "1"),
            ("links", "0.8,0.5"),
            ("grasp-radius", "0.3"),
        ],
    ),
    (
        "workspace",
        &[
            ("base-side", "5"),
            ("links", "0.8,0.5"),
            ("grasp-radius", "0.3"),
        ],
    ),
    (
        "workspace",
        &[
            ("base-side", "1"),
            ("links", "0.8,0.5"),
            ("grasp-radius", "0.3"),
            ("phi-range", "0..30"),
        ],
    ),
    (
        "workspace",
        &[
            ("base-side", "5"),
            ("links", "0.8,0.5"),
            ("grasp-radius", "0.3"),
            ("phi-range", "0..30"),
        ],
    ),
    ("criteria", &[("base-side", "1"), ("links", "0.8,0.5")]),
    ("chart", &[("base-side", "1"), ("links", "0.8,0.5")]),
    (
        "chart",
        &[("base-side", "1"), ("links", "0.8,0.5"), ("x", "reach")],
    ),
    (
        "orientation",
        &[
            ("base-side", "1"),
            ("links", "0.8,0.5"),
            ("grasp-radius", "0.3"),
            ("profile", "12"),
        ],
    ),
    (
        "orientation",
        &[
            ("base-side", "1"),
            ("links", "0.8,0.5"),
            ("grasp-radius", "0.3"),
        ],
    ),
    (
        "atlas",
        &[
            ("base-side", "1"),
            ("grasp-radius", "0.3"),
            ("l1", "0.2..1"),
            ("l2", "0.2..1"),
            ("grid", "4"),
        ],
    ),
    (
        "atlas",
        &[
            ("base-side", "1"),
            ("grasp-radius", "0.3"),
            ("l1", "0.2..1"),
            ("l2", "0.2..1"),
            ("grid", "3"),
            ("metric", "orientation"),
        ],
    ),
    (
        "atlas",
        &[
            ("total-length", "1"),
            ("ratio", "0.5..2"),
            ("palm", "1..3"),
            ("grasp-radius", "0.3"),
            ("grid", "3"),
        ],
    ),
    (
        "optimize",
        &[
            ("base-side", "0.5..2"),
            ("links", "0.1..0.9,0.1..0.9"),
            ("grasp-radius", "0.3"),
            ("total-length", "1"),
            ("starts", "2"),
        ],
    ),
];

/// The answer's JSON twice: as `/api/<command>` gives it (its JSON rendering, parsed) and as
/// `/view/<command>` embeds it (the answer serialised into a value).
fn answer_json(name: &str, pairs: &[(&str, &str)]) -> [Value; 2] {
    let pairs: Vec<(String, String)> = pairs
        .iter()
        .map(|(k, v)| ((*k).to_owned(), (*v).to_owned()))
        .collect();
    let request =
        Request::from_query(name, &pairs, None).unwrap_or_else(|e| panic!("{name} {pairs:?}: {e}"));
    let answer = run(&request).unwrap_or_else(|e| panic!("{name} {pairs:?}: {e}"));
    let rendered = answer.render(Format::Json).expect("JSON");
    [
        serde_json::from_str(&rendered).expect("JSON"),
        serde_json::to_value(&answer).expect("JSON"),
    ]
}

#[test]
fn every_answer_matches_its_schema() {
    let validator = Validator::new();
    let any = serde_json::to_value(<Answer as utoipa::PartialSchema>::schema()).expect("JSON");
    for (name, pairs) in EXAMPLES {
        let schema = serde_json::to_value(answer_schema(name).expect("a command")).expect("JSON");
        for value in answer_json(name, pairs) {
            // Its own schema, and the schema of any answer (untagged: exactly one of the
            // commands' answers must match, or an answer could pass for another's).
            for schema in [&schema, &any] {
                let errors = validator.errors(schema, &value, name, true);
                assert!(
                    errors.is_empty(),
                    "{name} {pairs:?}:\n{}\n{value:#}",
                    errors.join("\n")
                );
            }
        }
    }
}

#[test]
fn every_command_has_an_example_and_a_schema() {
    for spec in COMMANDS {
        assert!(
            EXAMPLES.iter().any(|(name, _)| *name == spec.name),
            "no example of {}",
            spec.name
        );
        let schema =
            serde_json::to_value(answer_schema(spec.name).expect("a command")).expect("JSON");
        let reference = schema["$ref"].as_str().expect("a reference");
        Validator::new().resolve(reference);
    }
    assert!(answer_schema("no-such-command").is_err());
    assert!(command("no-such-command").is_err());
}

/// The validator catches what it should: a value of the wrong type, a missing required
/// property, an undeclared one (at the top, in a list, in a flattened part), a null where a
/// number is required, a word outside an enum, an internally tagged variant that is not one.
#[test]
fn the_validator_refuses_answers_that_break_their_schema() {
    let validator = Validator::new();
    /// A command, its query, what is broken and how.
    type Case = (
        &'static str,
        &'static [(&'static str, &'static str)],
        &'static str,
        fn(&mut Value),
    );
    const WORKSPACE: &[(&str, &str)] = &[
        ("base-side", "1"),
        ("links", "0.8,0.5"),
        ("grasp-radius", "0.3"),
    ];
    const MOBILITY: &[(&str, &str)] = &[("joints", "0,3,3,3"), ("contact-dof", "3")];
    let cases: [Case; 10] = [
        ("workspace", WORKSPACE, "a string area", |v| {
            v["area"] = Value::from("1")
        }),
        ("workspace", WORKSPACE, "no area", |v| {
            v.as_object_mut().expect("an object").remove("area");
        }),
        ("workspace", WORKSPACE, "a null area", |v| {
            v["area"] = Value::Null
        }),
        ("workspace", WORKSPACE, "an undeclared field", |v| {
            v["extra"] = Value::from(1)
        }),
        ("workspace", WORKSPACE, "an outcome outside the enum", |v| {
            v["outcome"] = Value::from("everywhere")
        }),
        (
            "workspace",
            WORKSPACE,
            "a point of three coordinates",
            |v| v["arcs"][0]["center"] = serde_json::json!([0.0, 0.0, 0.0]),
        ),
        (
            "workspace",
            WORKSPACE,
            "an undeclared field in an arc",
            |v| v["arcs"][0]["extra"] = Value::from(1),
        ),
        (
            "mobility",
            MOBILITY,
            "an undeclared field in a check",
            |v| v["checks"][0]["extra"] = Value::from(1),
        ),
        ("mobility", MOBILITY, "a condition that is none", |v| {
            v["checks"][0]["condition"] = Value::from("nonsense")
        }),
        (
            "mobility",
            MOBILITY,
            "a subchain without its fingers",
            |v| {
                let checks = v["checks"].as_array_mut().expect("a list");
                let subchain = checks
                    .iter_mut()
                    .find(|c| c["condition"] == "subchain")
                    .expect("a subchain check");
                subchain
                    .as_object_mut()
                    .expect("an object")
                    .remove("fingers");
            },
        ),
    ];
    for (name, pairs, what, breaks) in cases {
        let schema = serde_json::to_value(answer_schema(name).expect("a command")).expect("JSON");
        let [good, _] = answer_json(name, pairs);
        assert_eq!(
            validator.errors(&schema, &good, name, true),
            Vec::<String>::new()
        );
        let mut value = good.clone();
        breaks(&mut value);
        assert!(
            !validator.errors(&schema, &value, name, true).is_empty(),
            "{name}: {what} passed"
        );
    }
}
