//! The examples of a command's options (shown in the OpenAPI document), taken together, make a
//! request the command answers: a reader who copies them gets an answer, not an error.

use handsynth_commands::{COMMANDS, Request, run};

#[test]
fn every_commands_examples_make_a_request_it_answers() {
    for command in COMMANDS {
        let pairs: Vec<(String, String)> = command
            .options()
            .filter_map(|o| o.example.map(|e| (o.name.to_owned(), e.to_owned())))
            .collect();
        let request = Request::from_query(command.name, &pairs, None)
            .unwrap_or_else(|e| panic!("{}: {pairs:?}: {e}", command.name));
        let answer = run(&request).unwrap_or_else(|e| panic!("{}: {pairs:?}: {e}", command.name));
        assert!(
            answer.render(handsynth_commands::Format::Json).is_ok(),
            "{}",
            command.name
        );
        if command.draws {
            assert!(answer.svg().is_some(), "{}", command.name);
        }
    }
}
