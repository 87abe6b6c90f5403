//! The API's OpenAPI 3.1 document, generated from the command layer's description of every
//! command and option ([`handsynth_commands::COMMANDS`]) and from its answer types' schemas
//! ([`handsynth_commands::answer_schema`], derived from the types that serialise the answers),
//! so that it cannot drift from what the routes accept or answer. Served at `/api/openapi.json`.

use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use handsynth_commands::{
    COMMANDS, CommandSpec, OptionSpec, ValueKind, answer_components, answer_schema,
};
use utoipa::openapi::path::{
    HttpMethod, OperationBuilder, ParameterBuilder, ParameterIn, PathItem, PathsBuilder,
};
use utoipa::openapi::request_body::RequestBodyBuilder;
use utoipa::openapi::schema::{ComponentsBuilder, ObjectBuilder, Schema, Type};
use utoipa::openapi::{
    Content, InfoBuilder, OpenApi, OpenApiBuilder, RefOr, Required, ResponseBuilder,
    ResponsesBuilder,
};

/// The schema of an option's value: a boolean for a switch, a non-negative integer for a count,
/// a string (checked by the command layer) for the rest.
fn value_schema(option: &OptionSpec) -> ObjectBuilder {
    let schema = ObjectBuilder::new();
    match option.kind {
        ValueKind::Flag => schema.schema_type(Type::Boolean),
        ValueKind::Count => schema.schema_type(Type::Integer).minimum(Some(0)),
        ValueKind::Choice(words) => schema
            .schema_type(Type::String)
            .enum_values(Some(words.iter().copied())),
        _ => schema.schema_type(Type::String),
    }
}

/// An option's example as the JSON value its schema types: a number for a count, else text.
fn example_value(option: &OptionSpec, example: &str) -> serde_json::Value {
    match (option.kind, example.parse::<u64>()) {
        (ValueKind::Count, Ok(n)) => serde_json::Value::from(n),
        _ => serde_json::Value::from(example),
    }
}

/// `{"error": "…"}`, the body of every failure.
fn error_schema() -> ObjectBuilder {
    ObjectBuilder::new()
        .schema_type(Type::Object)
        .property(
            "error",
            ObjectBuilder::new()
                .schema_type(Type::String)
                .description(Some("One line: what was wrong, naming the value.")),
        )
        .required("error")
}

/// One operation: the command's options as query parameters, its answer as `content_type`.
fn operation(
    command: &CommandSpec,
    method: HttpMethod,
    content_type: &str,
    answer: RefOr<Schema>,
) -> PathItem {
    let mut op = OperationBuilder::new()
        .summary(Some(command.about))
        .operation_id(Some(format!(
            "{}_{}_{}",
            match method {
                HttpMethod::Post => "post",
                _ => "get",
            },
            content_type
                .split('/')
                .nth(1)
                .unwrap_or("json")
                .split(';')
                .next()
                .unwrap_or(""),
            command.name.replace('-', "_")
        )));
    for option in command.options() {
        let mut description = option.help.to_owned();
        if let Some(default) = option.default {
            description.push_str(&format!(" [default: {default}]"));
        }
        op = op.parameter(
            ParameterBuilder::new()
                .name(option.name)
                .parameter_in(ParameterIn::Query)
                .required(Required::False)
                .description(Some(description))
                .schema(Some(value_schema(option)))
                .example(option.example.map(|e| example_value(option, e))),
        );
    }
    if method == HttpMethod::Post {
        op = op.request_body(Some(
            RequestBodyBuilder::new()
                .description(Some(
                    "A hand file: TOML, [[finger]] tables of base, links and contact (the command line's --hand FILE).",
                ))
                .content("text/plain", Content::new(Some(ObjectBuilder::new().schema_type(Type::String))))
                .required(Some(Required::True))
                .build(),
        ));
    }
    let failure = |what: &str| {
        ResponseBuilder::new()
            .description(what)
            .content("application/json", Content::new(Some(error_schema())))
            .build()
    };
    let mut responses = ResponsesBuilder::new()
        .response(
            "200",
            ResponseBuilder::new()
                .description("The answer, as the command line gives it.")
                .content(content_type, Content::new(Some(answer)))
                .build(),
        )
        .response(
            "400",
            failure("Bad input: the command line's own one-line message."),
        )
        .response("503", failure("Busy, or the request ran out of time."));
    if method == HttpMethod::Post {
        responses = responses.response("413", failure("The hand file is too large."));
    }
    PathItem::new(method, op.responses(responses.build()))
}

/// `{"answer": …, "svg": "…"}`, the body of `/view/<command>`: the JSON answer and the picture.
fn view_schema(answer: RefOr<Schema>) -> RefOr<Schema> {
    ObjectBuilder::new()
        .schema_type(Type::Object)
        .property("answer", answer)
        .property(
            "svg",
            ObjectBuilder::new()
                .schema_type(Type::String)
                .description(Some(
                    "The picture, an SVG document (what /svg/<command> gives).",
                )),
        )
        .required("answer")
        .required("svg")
        .into()
}

/// A text answer: SVG or CSV.
fn text_schema() -> RefOr<Schema> {
    ObjectBuilder::new().schema_type(Type::String).into()
}

/// The whole document.
pub fn document() -> OpenApi {
    let mut paths = PathsBuilder::new();
    for command in COMMANDS {
        let answer =
            answer_schema(command.name).expect("every command of COMMANDS has an answer schema");
        let mut routes = vec![(
            format!("/api/{}", command.name),
            "application/json",
            answer.clone(),
        )];
        if command.draws {
            routes.push((
                format!("/svg/{}", command.name),
                "image/svg+xml",
                text_schema(),
            ));
            routes.push((
                format!("/view/{}", command.name),
                "application/json",
                view_schema(answer),
            ));
        }
        if command.tabulates {
            routes.push((format!("/csv/{}", command.name), "text/csv", text_schema()));
        }
        for (path, content_type, schema) in routes {
            paths = paths.path(
                &path,
                operation(command, HttpMethod::Get, content_type, schema.clone()),
            );
            if command.takes_hand {
                paths = paths.path(
                    &path,
                    operation(command, HttpMethod::Post, content_type, schema),
                );
            }
        }
    }
    OpenApiBuilder::new()
        .info(
            InfoBuilder::new()
                .title("handsynth")
                .version(env!("CARGO_PKG_VERSION"))
                .description(Some(
                    "Structural synthesis and workspace analysis of multi-fingered robot hands: every command of the handsynth command line, its options as query parameters.",
                ))
                .build(),
        )
        .paths(paths.build())
        .components(Some(
            ComponentsBuilder::new()
                .schemas_from_iter(answer_components())
                .build(),
        ))
        .build()
}

/// `GET /api/openapi.json`.
pub(crate) fn response() -> Response {
    match document().to_pretty_json() {
        Ok(body) => ([(header::CONTENT_TYPE, "application/json")], body).into_response(),
        Err(e) => (StatusCode::INTERNAL_SERVER_ERROR, e.to_string()).into_response(),
    }
}
