//! What the server offers (its capabilities) and what it takes from the
//! client's `initialize`: the position encoding, whether completions may be
//! snippets, and its own options (`initializationOptions`).

use crate::encoding::Encoding;
use lsp_types::{
    CodeActionKind, CodeActionOptions, CodeActionProviderCapability, ColorProviderCapability, CompletionOptions,
    HoverProviderCapability, InitializeParams, OneOf, RenameOptions, SaveOptions, ServerCapabilities,
    TextDocumentSyncCapability, TextDocumentSyncKind, TextDocumentSyncOptions, TextDocumentSyncSaveOptions,
    WorkDoneProgressOptions,
};
use serde::Deserialize;
use std::time::Duration;

/// How long a document's text must stay unchanged while typing before it is checked.
pub const DEFAULT_DEBOUNCE: Duration = Duration::from_millis(150);

/// The options a client may give in `initializationOptions`.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(rename_all = "camelCase")]
struct InitializationOptions {
    /// The debounce delay in milliseconds.
    debounce_ms: Option<u64>,
}

/// What the session agreed on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Session {
    /// How positions count characters.
    pub encoding: Encoding,
    /// True when completions may be snippets.
    pub snippets: bool,
    /// The debounce delay while typing.
    pub debounce: Duration,
}

impl Session {
    /// The session a client's `initialize` parameters ask for.
    pub fn from_params(params: &InitializeParams) -> Session {
        let capabilities = &params.capabilities;
        let offered = capabilities
            .general
            .as_ref()
            .and_then(|general| general.position_encodings.as_deref());
        let snippets = capabilities
            .text_document
            .as_ref()
            .and_then(|text| text.completion.as_ref())
            .and_then(|completion| completion.completion_item.as_ref())
            .and_then(|item| item.snippet_support)
            .unwrap_or(false);
        let options: InitializationOptions = params
            .initialization_options
            .clone()
            .and_then(|value| serde_json::from_value(value).ok())
            .unwrap_or_default();
        Session {
            encoding: Encoding::negotiate(offered),
            snippets,
            debounce: options
                .debounce_ms
                .map_or(DEFAULT_DEBOUNCE, |ms| Duration::from_millis(ms.min(10_000))),
        }
    }

    /// The capabilities the server announces.
    pub fn capabilities(&self) -> ServerCapabilities {
        ServerCapabilities {
            position_encoding: Some(self.encoding.kind()),
            text_document_sync: Some(TextDocumentSyncCapability::Options(TextDocumentSyncOptions {
                open_close: Some(true),
                change: Some(TextDocumentSyncKind::INCREMENTAL),
                save: Some(TextDocumentSyncSaveOptions::SaveOptions(SaveOptions {
                    include_text: Some(false),
                })),
                ..TextDocumentSyncOptions::default()
            })),
            hover_provider: Some(HoverProviderCapability::Simple(true)),
            completion_provider: Some(CompletionOptions {
                trigger_characters: Some(vec!["/".to_string()]),
                ..CompletionOptions::default()
            }),
            definition_provider: Some(OneOf::Left(true)),
            references_provider: Some(OneOf::Left(true)),
            rename_provider: Some(OneOf::Right(RenameOptions {
                prepare_provider: Some(true),
                work_done_progress_options: WorkDoneProgressOptions::default(),
            })),
            document_symbol_provider: Some(OneOf::Left(true)),
            color_provider: Some(ColorProviderCapability::Simple(true)),
            code_action_provider: Some(CodeActionProviderCapability::Options(CodeActionOptions {
                code_action_kinds: Some(vec![CodeActionKind::QUICKFIX]),
                ..CodeActionOptions::default()
            })),
            document_formatting_provider: Some(OneOf::Left(true)),
            ..ServerCapabilities::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bare_client_gets_utf16_plain_text_and_the_default_delay() {
        let params: InitializeParams =
            serde_json::from_value(serde_json::json!({"capabilities": {}})).expect("minimal params");
        let session = Session::from_params(&params);
        assert_eq!(session.encoding, Encoding::Utf16);
        assert!(!session.snippets);
        assert_eq!(session.debounce, DEFAULT_DEBOUNCE);
    }

    #[test]
    fn utf8_snippets_and_a_delay_are_taken_when_offered() {
        let params: InitializeParams = serde_json::from_value(serde_json::json!({
            "capabilities": {
                "general": {"positionEncodings": ["utf-16", "utf-8"]},
                "textDocument": {"completion": {"completionItem": {"snippetSupport": true}}}
            },
            "initializationOptions": {"debounceMs": 20}
        }))
        .expect("params");
        let session = Session::from_params(&params);
        assert_eq!(session.encoding, Encoding::Utf8);
        assert!(session.snippets);
        assert_eq!(session.debounce, Duration::from_millis(20));
        let announced = serde_json::to_value(session.capabilities()).expect("JSON");
        assert_eq!(announced["positionEncoding"], "utf-8");
        assert_eq!(announced["textDocumentSync"]["change"], 2);
    }
}
