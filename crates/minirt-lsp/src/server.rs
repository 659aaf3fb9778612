//! The server's loop: the `initialize` handshake, then every message in
//! order until `exit` (or until the client goes away). Notifications keep
//! the documents up to date and give the checker its orders; requests are
//! answered at once from the documents (an unknown method, bad parameters
//! or a document that is not open get an error response; a panic, should
//! one ever happen, an internal-error response, and the loop goes on).

use crate::capabilities::Session;
use crate::checker::{Checked, Checker, Job, Order};
use crate::documents::Document;
use crate::requests::Context;
use crate::{Outcome, ServeError};
use crossbeam_channel::{select, Receiver};
use lsp_server::{Connection, ErrorCode, Message, Notification, Request, RequestId, Response, ResponseError};
use lsp_types::notification::{
    DidChangeTextDocument, DidChangeWatchedFiles, DidCloseTextDocument, DidOpenTextDocument, DidSaveTextDocument, Exit,
    Notification as _,
};
use lsp_types::request::{
    CodeActionRequest, ColorPresentationRequest, Completion, DocumentColor, DocumentSymbolRequest, Formatting,
    GotoDefinition, HoverRequest, Initialize, PrepareRenameRequest, References, Rename, Request as _, Shutdown,
};
use lsp_types::{InitializeParams, InitializeResult, ServerInfo};
use minirt::NoAssets;
use minirt_editor::check::{check, Check};
use serde::de::DeserializeOwned;
use serde_json::Value;
use std::collections::HashMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;
use std::time::Duration;

/// What a handler answers: a result to send, or an error response.
type Answer = Result<Value, ResponseError>;

/// An error response.
fn failure(code: ErrorCode, message: impl Into<String>) -> ResponseError {
    ResponseError {
        code: code as i32,
        message: message.into(),
        data: None,
    }
}

/// The parameters of `request`, or an invalid-params error.
fn params<P: DeserializeOwned>(request: &Request) -> Result<P, ResponseError> {
    serde_json::from_value(request.params.clone())
        .map_err(|error| failure(ErrorCode::InvalidParams, format!("{}: {error}", request.method)))
}

/// `value` as JSON (nothing this server answers fails to serialise).
fn json(value: impl serde::Serialize) -> Answer {
    serde_json::to_value(value).map_err(|error| failure(ErrorCode::InternalError, error.to_string()))
}

/// Waits for `initialize` and answers it; requests before it get
/// ServerNotInitialized. `None` when the client went away or said `exit` first.
fn handshake(connection: &Connection) -> Option<Session> {
    loop {
        let message = connection.receiver.recv().ok()?;
        match message {
            Message::Request(request) if request.method == Initialize::METHOD => {
                let parsed: Result<InitializeParams, _> = params(&request);
                match parsed {
                    Ok(initialize) => {
                        let session = Session::from_params(&initialize);
                        let result = InitializeResult {
                            capabilities: session.capabilities(),
                            server_info: Some(ServerInfo {
                                name: "minirt".to_string(),
                                version: Some(env!("CARGO_PKG_VERSION").to_string()),
                            }),
                        };
                        let answer = json(result);
                        send(connection, request.id, answer);
                        return Some(session);
                    }
                    Err(error) => send(connection, request.id, Err(error)),
                }
            }
            Message::Request(request) => send(
                connection,
                request.id,
                Err(failure(
                    ErrorCode::ServerNotInitialized,
                    "the server has not been initialized",
                )),
            ),
            Message::Notification(notification) if notification.method == Exit::METHOD => return None,
            Message::Notification(_) | Message::Response(_) => {}
        }
    }
}

/// Sends a response (dropped if the client has gone).
fn send(connection: &Connection, id: RequestId, answer: Answer) {
    let response = Response {
        id,
        response_result: answer,
    };
    let _ = connection.sender.send(Message::Response(response));
}

/// Serves `connection` until `exit` or until the client goes away.
pub fn serve(connection: &Connection) -> Result<Outcome, ServeError> {
    let Some(session) = handshake(connection) else {
        return Ok(Outcome::Disconnected);
    };
    let (results, checked) = crossbeam_channel::unbounded();
    let checker = Checker::start(connection.sender.clone(), results, session.encoding).map_err(ServeError::Thread)?;
    let mut server = Server {
        session,
        documents: HashMap::new(),
        checker: &checker,
        checks: HashMap::new(),
        shut_down: false,
    };
    let outcome = server.run(connection, &checked);
    checker.stop();
    Ok(outcome)
}

/// The server's state between messages.
struct Server<'c> {
    session: Session,
    documents: HashMap<String, Document>,
    checker: &'c Checker,
    /// The last check of each document, with the version checked.
    checks: HashMap<String, (i32, Arc<Check>)>,
    shut_down: bool,
}

impl Server<'_> {
    /// The loop.
    fn run(&mut self, connection: &Connection, checked: &Receiver<Checked>) -> Outcome {
        loop {
            select! {
                recv(connection.receiver) -> message => match message {
                    Ok(Message::Request(request)) => {
                        let id = request.id.clone();
                        let answer = catch_unwind(AssertUnwindSafe(|| self.answer(&request)))
                            .unwrap_or_else(|_| Err(failure(ErrorCode::InternalError, "the server failed on this request")));
                        send(connection, id, answer);
                    }
                    Ok(Message::Notification(notification)) => {
                        if notification.method == Exit::METHOD {
                            return Outcome::Exited { after_shutdown: self.shut_down };
                        }
                        let _ = catch_unwind(AssertUnwindSafe(|| self.notice(notification)));
                    }
                    Ok(Message::Response(_)) => {}
                    Err(_) => return Outcome::Disconnected,
                },
                recv(checked) -> result => {
                    if let Ok(result) = result {
                        self.checks.insert(result.uri, (result.version, result.check));
                    }
                }
            }
        }
    }

    /// The document `uri` and the session, or an error for a document not open.
    fn context(&self, uri: &lsp_types::Uri) -> Result<Context<'_>, ResponseError> {
        let document = self
            .documents
            .get(uri.as_str())
            .ok_or_else(|| failure(ErrorCode::InvalidParams, format!("`{}` is not open", uri.as_str())))?;
        Ok(Context {
            document,
            session: &self.session,
        })
    }

    /// The answer to `request`.
    fn answer(&mut self, request: &Request) -> Answer {
        if self.shut_down {
            return Err(failure(ErrorCode::InvalidRequest, "the server is shutting down"));
        }
        match request.method.as_str() {
            Shutdown::METHOD => {
                self.shut_down = true;
                Ok(Value::Null)
            }
            Initialize::METHOD => Err(failure(ErrorCode::InvalidRequest, "the server is already initialized")),
            HoverRequest::METHOD => {
                let p: lsp_types::HoverParams = params(request)?;
                let at = p.text_document_position_params;
                json(self.context(&at.text_document.uri)?.hover(at.position))
            }
            Completion::METHOD => {
                let p: lsp_types::CompletionParams = params(request)?;
                let at = p.text_document_position;
                json(self.context(&at.text_document.uri)?.completion(at.position))
            }
            GotoDefinition::METHOD => {
                let p: lsp_types::GotoDefinitionParams = params(request)?;
                let at = p.text_document_position_params;
                json(self.context(&at.text_document.uri)?.definition(at.position))
            }
            References::METHOD => {
                let p: lsp_types::ReferenceParams = params(request)?;
                let at = p.text_document_position;
                let context = self.context(&at.text_document.uri)?;
                json(context.references(at.position, p.context.include_declaration))
            }
            PrepareRenameRequest::METHOD => {
                let p: lsp_types::TextDocumentPositionParams = params(request)?;
                json(self.context(&p.text_document.uri)?.prepare_rename(p.position))
            }
            Rename::METHOD => {
                let p: lsp_types::RenameParams = params(request)?;
                let at = p.text_document_position;
                let context = self.context(&at.text_document.uri)?;
                let edit = context
                    .rename(at.position, &p.new_name)
                    .map_err(|error| failure(ErrorCode::RequestFailed, error.to_string()))?;
                json(edit)
            }
            DocumentSymbolRequest::METHOD => {
                let p: lsp_types::DocumentSymbolParams = params(request)?;
                json(self.context(&p.text_document.uri)?.symbols())
            }
            DocumentColor::METHOD => {
                let p: lsp_types::DocumentColorParams = params(request)?;
                json(self.context(&p.text_document.uri)?.colors())
            }
            ColorPresentationRequest::METHOD => {
                let p: lsp_types::ColorPresentationParams = params(request)?;
                json(Context::color_presentation(p.color, p.range))
            }
            CodeActionRequest::METHOD => {
                let p: lsp_types::CodeActionParams = params(request)?;
                let check = self.current_check(p.text_document.uri.as_str());
                json(self.context(&p.text_document.uri)?.code_actions(p.range, &check))
            }
            Formatting::METHOD => {
                let p: lsp_types::DocumentFormattingParams = params(request)?;
                json(self.context(&p.text_document.uri)?.formatting())
            }
            other => Err(failure(ErrorCode::MethodNotFound, format!("unknown method `{other}`"))),
        }
    }

    /// The check of the document's current text: the checker's when it is
    /// of this version, else one made now without reading files (names and
    /// syntax are what quick fixes need).
    fn current_check(&self, uri: &str) -> Arc<Check> {
        let Some(document) = self.documents.get(uri) else {
            return Arc::new(Check::default());
        };
        match self.checks.get(uri) {
            Some((version, check)) if *version == document.version => check.clone(),
            _ => Arc::new(check(document.text(), document.path.as_deref(), &NoAssets)),
        }
    }

    /// Orders a check of document `uri` after `delay`.
    fn order_check(&self, uri: &str, delay: Duration) {
        if let Some(document) = self.documents.get(uri) {
            self.checker.order(Order::Check(Job {
                uri: document.uri.clone(),
                path: document.path.clone(),
                version: document.version,
                text: document.shared_text(),
                delay,
            }));
        }
    }

    /// Acts on a notification (one with bad parameters is dropped).
    fn notice(&mut self, notification: Notification) {
        match notification.method.as_str() {
            DidOpenTextDocument::METHOD => {
                let Ok(p) = notification.extract::<lsp_types::DidOpenTextDocumentParams>(DidOpenTextDocument::METHOD)
                else {
                    return;
                };
                let item = p.text_document;
                let uri = item.uri.as_str().to_string();
                self.documents
                    .insert(uri.clone(), Document::new(uri.clone(), &item.text, item.version));
                self.order_check(&uri, Duration::ZERO);
            }
            DidChangeTextDocument::METHOD => {
                let Ok(p) =
                    notification.extract::<lsp_types::DidChangeTextDocumentParams>(DidChangeTextDocument::METHOD)
                else {
                    return;
                };
                let uri = p.text_document.uri.as_str().to_string();
                if let Some(document) = self.documents.get_mut(&uri) {
                    document.apply(p.content_changes, p.text_document.version, self.session.encoding);
                    self.order_check(&uri, self.session.debounce);
                }
            }
            DidSaveTextDocument::METHOD => {
                if let Ok(p) = notification.extract::<lsp_types::DidSaveTextDocumentParams>(DidSaveTextDocument::METHOD)
                {
                    self.order_check(p.text_document.uri.as_str(), Duration::ZERO);
                }
            }
            DidCloseTextDocument::METHOD => {
                if let Ok(p) =
                    notification.extract::<lsp_types::DidCloseTextDocumentParams>(DidCloseTextDocument::METHOD)
                {
                    let uri = p.text_document.uri.as_str().to_string();
                    self.documents.remove(&uri);
                    self.checks.remove(&uri);
                    self.checker.order(Order::Forget(uri));
                }
            }
            DidChangeWatchedFiles::METHOD => {
                // A texture or model may have changed: check every open scene again.
                let uris: Vec<String> = self.documents.keys().cloned().collect();
                for uri in uris {
                    self.order_check(&uri, self.session.debounce);
                }
            }
            _ => {}
        }
    }
}
