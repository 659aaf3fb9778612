//! The server over an in-memory connection, as a client sees it: one test
//! per request it answers, on documents that live only in the messages,
//! and the ways a session can end.

use lsp_server::{Connection, Message, Notification, Request, RequestId, Response};
use minirt_lsp::{serve, Outcome};
use serde_json::{json, Value};
use std::thread::JoinHandle;
use std::time::Duration;

/// The client's end of a session with a server on its own thread.
struct Client {
    connection: Connection,
    server: Option<JoinHandle<Outcome>>,
    next_id: i32,
    /// Notifications received while waiting for a response.
    notifications: Vec<Notification>,
}

const URI: &str = "file:///tmp/minirt-lsp-test/scene.rt";

/// A scene with an unknown identifier (line 3), an undefined material
/// (line 4) and a non-ASCII comment before them.
const BROKEN: &str = "A 0.2 255,255,255   # ambient é𝄞\nC 0,0,-5 0,0,1 70\nsph 0,0,0 2 255,0,0\nsp 𝄞 1 9,9,9\nsp 0,1,0 1 10,20,30 shinny\nMA shiny 230,60,60 0.3 0.9 0.5 40\n";

impl Client {
    /// A server started and initialized with `capabilities`.
    fn start(capabilities: Value) -> Client {
        let (server_end, connection) = Connection::memory();
        let server = std::thread::spawn(move || serve(&server_end).unwrap_or(Outcome::Disconnected));
        let mut client = Client {
            connection,
            server: Some(server),
            next_id: 0,
            notifications: Vec::new(),
        };
        let init = client.request(
            "initialize",
            json!({"capabilities": capabilities, "initializationOptions": {"debounceMs": 10}}),
        );
        assert!(init.response_result.is_ok(), "{init:?}");
        client.notify("initialized", json!({}));
        client
    }

    fn utf16() -> Client {
        Client::start(json!({"textDocument": {"completion": {"completionItem": {"snippetSupport": true}}}}))
    }

    fn notify(&self, method: &str, params: Value) {
        let message = Message::Notification(Notification::new(method.to_string(), params));
        self.connection.sender.send(message).expect("the server is listening");
    }

    fn request(&mut self, method: &str, params: Value) -> Response {
        self.next_id += 1;
        let id = RequestId::from(self.next_id);
        let request = Request::new(id.clone(), method.to_string(), params);
        self.connection.sender.send(Message::Request(request)).expect("sent");
        loop {
            match self.connection.receiver.recv_timeout(Duration::from_secs(20)) {
                Ok(Message::Response(response)) if response.id == id => return response,
                Ok(Message::Notification(notification)) => self.notifications.push(notification),
                Ok(other) => panic!("unexpected {other:?}"),
                Err(error) => panic!("no response to {method}: {error}"),
            }
        }
    }

    /// The result of a request that must succeed.
    fn result(&mut self, method: &str, params: Value) -> Value {
        let response = self.request(method, params);
        response
            .response_result
            .unwrap_or_else(|error| panic!("{method}: {error:?}"))
    }

    fn open(&self, uri: &str, text: &str) {
        self.notify(
            "textDocument/didOpen",
            json!({"textDocument": {"uri": uri, "languageId": "minirt", "version": 1, "text": text}}),
        );
    }

    /// The next diagnostics published for `uri` (earlier ones already received count).
    fn diagnostics(&mut self, uri: &str) -> Vec<Value> {
        loop {
            if let Some(at) = self
                .notifications
                .iter()
                .position(|n| n.method == "textDocument/publishDiagnostics" && n.params["uri"] == uri)
            {
                let found = self.notifications.remove(at);
                return found.params["diagnostics"].as_array().cloned().unwrap_or_default();
            }
            match self.connection.receiver.recv_timeout(Duration::from_secs(20)) {
                Ok(Message::Notification(notification)) => self.notifications.push(notification),
                Ok(other) => panic!("unexpected {other:?}"),
                Err(error) => panic!("no diagnostics: {error}"),
            }
        }
    }

    fn at(&self, line: u32, character: u32) -> Value {
        json!({"textDocument": {"uri": URI}, "position": {"line": line, "character": character}})
    }

    /// Ends the session properly and says how the server ended.
    fn finish(mut self) -> Outcome {
        let shutdown = self.request("shutdown", Value::Null);
        assert_eq!(shutdown.response_result.ok(), Some(Value::Null));
        self.notify("exit", Value::Null);
        self.server
            .take()
            .map_or(Outcome::Disconnected, |s| s.join().unwrap_or(Outcome::Disconnected))
    }
}

#[test]
fn diagnostics_are_those_of_the_check_at_utf16_columns() {
    let mut client = Client::utf16();
    client.open(URI, BROKEN);
    let diagnostics = client.diagnostics(URI);
    let places: Vec<(u64, u64, u64, &str)> = diagnostics
        .iter()
        .map(|d| {
            let range = &d["range"];
            let start = &range["start"];
            (
                start["line"].as_u64().unwrap_or(99),
                start["character"].as_u64().unwrap_or(99),
                range["end"]["character"].as_u64().unwrap_or(99),
                d["code"].as_str().unwrap_or(""),
            )
        })
        .collect();
    assert_eq!(
        places,
        [
            (2, 0, 3, "UnknownIdentifier"),
            (3, 3, 5, "MalformedVector"),
            (4, 20, 26, "UndefinedName")
        ],
        "{diagnostics:?}"
    );
    assert!(diagnostics[2]["message"]
        .as_str()
        .unwrap_or("")
        .contains("did you mean `shiny`?"));
    assert_eq!(client.finish(), Outcome::Exited { after_shutdown: true });
}

#[test]
fn utf8_is_negotiated_when_offered() {
    let mut client = Client::start(json!({"general": {"positionEncodings": ["utf-8", "utf-16"]}}));
    client.open(URI, BROKEN);
    let diagnostics = client.diagnostics(URI);
    assert_eq!(diagnostics[1]["range"]["end"]["character"], 7, "𝄞 is 4 bytes");
    assert_eq!(client.finish(), Outcome::Exited { after_shutdown: true });
}

#[test]
fn incremental_edits_clear_the_diagnostics() {
    let mut client = Client::utf16();
    client.open(URI, BROKEN);
    assert_eq!(client.diagnostics(URI).len(), 3);
    let edit = |line: u32, from: u32, to: u32, text: &str| json!({"range": {"start": {"line": line, "character": from}, "end": {"line": line, "character": to}}, "text": text});
    client.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": URI, "version": 2}, "contentChanges": [
            edit(2, 2, 3, ""), edit(3, 3, 5, "0,0,0"), edit(4, 23, 24, "")
        ]}),
    );
    let diagnostics = client.diagnostics(URI);
    assert_eq!(diagnostics, Vec::<Value>::new());
    assert_eq!(client.finish(), Outcome::Exited { after_shutdown: true });
}

#[test]
fn hover_on_an_identifier_a_field_and_a_name() {
    let mut client = Client::utf16();
    client.open(URI, BROKEN);
    let element = client.result("textDocument/hover", client.at(3, 0));
    assert!(element["contents"]["value"]
        .as_str()
        .unwrap_or("")
        .starts_with("**`sp`** — sphere"));
    let field = client.result("textDocument/hover", client.at(4, 10));
    let text = field["contents"]["value"].as_str().unwrap_or("");
    assert!(text.starts_with("**sphere diameter — must be > 0**"), "{text}");
    assert_eq!(field["range"]["start"]["character"], 9);
    let name = client.result("textDocument/hover", client.at(5, 4));
    assert!(name["contents"]["value"]
        .as_str()
        .unwrap_or("")
        .contains("defined on line 6"));
    let nothing = client.result("textDocument/hover", client.at(40, 0));
    assert_eq!(nothing, Value::Null);
    client.finish();
}

#[test]
fn completion_of_identifiers_and_names() {
    let mut client = Client::utf16();
    client.open(URI, "MA shiny 1,1,1 0 1 0 1\n\nsp 0,0,0 1 9,9,9 \n");
    let identifiers = client.result("textDocument/completion", client.at(1, 0));
    let items = identifiers.as_array().cloned().unwrap_or_default();
    let sphere = items.iter().find(|i| i["label"] == "sp").cloned().unwrap_or_default();
    assert_eq!(sphere["textEdit"]["newText"], "sp ${1:0,0,0} ${2:1} ${3:255,255,255}");
    assert_eq!(sphere["insertTextFormat"], 2);
    let names = client.result("textDocument/completion", client.at(2, 17));
    let labels: Vec<&Value> = names
        .as_array()
        .map(|a| a.iter().map(|i| &i["label"]).collect())
        .unwrap_or_default();
    assert_eq!(labels, [&json!("shiny")]);
    client.finish();
}

#[test]
fn plain_text_completion_without_snippet_support() {
    let mut client = Client::start(json!({}));
    client.open(URI, "");
    let items = client.result("textDocument/completion", client.at(0, 0));
    let sphere = items
        .as_array()
        .and_then(|a| a.iter().find(|i| i["label"] == "sp").cloned())
        .unwrap_or_default();
    assert_eq!(sphere["textEdit"]["newText"], "sp 0,0,0 1 255,255,255");
    assert_eq!(sphere["insertTextFormat"], 1);
    client.finish();
}

#[test]
fn definition_references_and_rename() {
    let mut client = Client::utf16();
    let text = "sp 0,0,0 1 9,9,9 red\nM red 255,0,0 0\npl 0,0,0 0,1,0 9,9,9 red\n";
    client.open(URI, text);
    let definition = client.result("textDocument/definition", client.at(2, 22));
    assert_eq!(definition["range"]["start"], json!({"line": 1, "character": 2}));
    let mut params = client.at(0, 18);
    params["context"] = json!({"includeDeclaration": true});
    let references = client.result("textDocument/references", params);
    assert_eq!(references.as_array().map(Vec::len), Some(3));
    let prepared = client.result("textDocument/prepareRename", client.at(1, 3));
    assert_eq!(prepared["start"], json!({"line": 1, "character": 2}));
    let mut params = client.at(1, 3);
    params["newName"] = json!("crimson");
    let edit = client.result("textDocument/rename", params);
    assert_eq!(edit["changes"][URI].as_array().map(Vec::len), Some(3));
    let mut params = client.at(1, 3);
    params["newName"] = json!("2fast");
    let refused = client.request("textDocument/rename", params);
    assert!(refused.response_result.is_err());
    client.finish();
}

#[test]
fn outline_colors_and_presentations() {
    let mut client = Client::utf16();
    client.open(URI, BROKEN);
    let symbols = client.result("textDocument/documentSymbol", json!({"textDocument": {"uri": URI}}));
    let names: Vec<&str> = symbols
        .as_array()
        .map(|a| a.iter().filter_map(|s| s["name"].as_str()).collect())
        .unwrap_or_default();
    assert_eq!(names, ["ambient light", "camera", "spheres", "material shiny"]);
    let colors = client.result("textDocument/documentColor", json!({"textDocument": {"uri": URI}}));
    let colors = colors.as_array().cloned().unwrap_or_default();
    assert_eq!(colors.len(), 4, "not on the unknown `sph` line");
    assert_eq!(colors[2]["color"]["green"], json!(20.0f32 / 255.0));
    assert_eq!(colors[2]["range"]["start"], json!({"line": 4, "character": 11}));
    let presentation = client.result(
        "textDocument/colorPresentation",
        json!({"textDocument": {"uri": URI}, "color": {"red": 1.0, "green": 0.5, "blue": 0.0, "alpha": 1.0},
               "range": {"start": {"line": 4, "character": 11}, "end": {"line": 4, "character": 19}}}),
    );
    assert_eq!(presentation[0]["label"], "255,128,0");
    assert_eq!(presentation[0]["textEdit"]["newText"], "255,128,0");
    client.finish();
}

#[test]
fn quick_fixes_and_formatting() {
    let mut client = Client::utf16();
    client.open(URI, BROKEN);
    client.diagnostics(URI);
    let actions = client.result(
        "textDocument/codeAction",
        json!({"textDocument": {"uri": URI},
               "range": {"start": {"line": 2, "character": 1}, "end": {"line": 2, "character": 1}},
               "context": {"diagnostics": []}}),
    );
    let actions = actions.as_array().cloned().unwrap_or_default();
    assert_eq!(actions.len(), 1, "{actions:?}");
    assert_eq!(actions[0]["title"], "Replace `sph` with `sp`");
    assert_eq!(actions[0]["edit"]["changes"][URI][0]["newText"], "sp");
    let edits = client.result(
        "textDocument/formatting",
        json!({"textDocument": {"uri": URI}, "options": {"tabSize": 4, "insertSpaces": true}}),
    );
    let edits = edits.as_array().cloned().unwrap_or_default();
    assert_eq!(edits.len(), 2, "the `A` line's comment and the `sp` lines: {edits:?}");
    assert_eq!(edits[0]["newText"], "A 0.2 255,255,255 # ambient é𝄞");
    client.finish();
}

#[test]
fn unknown_methods_bad_params_and_unopened_files_get_errors() {
    let mut client = Client::utf16();
    let unknown = client.request("textDocument/semanticTokens/full", json!({}));
    assert_eq!(unknown.response_result.map_err(|e| e.code), Err(-32601));
    let bad = client.request("textDocument/hover", json!({"nonsense": true}));
    assert_eq!(bad.response_result.map_err(|e| e.code), Err(-32602));
    let unopened = client.request("textDocument/hover", client.at(0, 0));
    assert!(unopened.response_result.is_err());
    client.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": "file:///nope.rt", "version": 2}, "contentChanges": []}),
    );
    client.notify("$/unknownNotification", json!([1, 2]));
    client.notify("textDocument/didOpen", json!({"garbage": 1}));
    let unopened = client.request(
        "textDocument/documentColor",
        json!({"textDocument": {"uri": "file:///nope.rt"}}),
    );
    assert!(unopened.response_result.is_err());
    assert_eq!(client.finish(), Outcome::Exited { after_shutdown: true });
}

#[test]
fn requests_before_initialize_are_refused_and_a_lost_client_ends_the_server() {
    let (server_end, connection) = Connection::memory();
    let server = std::thread::spawn(move || serve(&server_end).ok());
    let id = RequestId::from(1);
    let early = Request::new(id.clone(), "textDocument/hover".to_string(), json!({}));
    connection.sender.send(Message::Request(early)).expect("sent");
    match connection.receiver.recv_timeout(Duration::from_secs(10)) {
        Ok(Message::Response(response)) => assert_eq!(response.response_result.map_err(|e| e.code), Err(-32002)),
        other => panic!("{other:?}"),
    }
    drop(connection);
    assert_eq!(server.join().ok().flatten(), Some(Outcome::Disconnected));
}

#[test]
fn exit_without_shutdown_is_not_clean() {
    let mut client = Client::utf16();
    client.open(URI, BROKEN);
    client.notify("exit", Value::Null);
    let outcome = client.server.take().map(|s| s.join().ok());
    assert_eq!(outcome, Some(Some(Outcome::Exited { after_shutdown: false })));
    assert!(!Outcome::Exited { after_shutdown: false }.is_clean());
}
