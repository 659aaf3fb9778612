//! The checker: a thread that checks documents as `minirt check` does
//! (textures and models read from disk beside the scene) and publishes
//! their diagnostics, so that the main loop keeps answering while a big
//! scene is read. Requests are debounced: a document is checked once its
//! text has stayed the same for its delay (none on open and save, a short
//! one while typing), only its latest text, and each result also goes back
//! to the main loop (for quick fixes).

use crate::diagnostics::{convert, parse_uri, Place, Published};
use crate::encoding::{Encoding, LineIndex};
use crossbeam_channel::{Receiver, RecvTimeoutError, Sender};
use lsp_server::{Message, Notification};
use lsp_types::notification::{Notification as _, PublishDiagnostics};
use lsp_types::PublishDiagnosticsParams;
use minirt::scene::FileLoader;
use minirt_editor::check::{check, Check};
use std::collections::{BTreeSet, HashMap};
use std::path::PathBuf;
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// A document to check.
#[derive(Debug, Clone)]
pub struct Job {
    /// Its URI.
    pub uri: String,
    /// Its file, if it has one.
    pub path: Option<PathBuf>,
    /// Its version.
    pub version: i32,
    /// Its text.
    pub text: Arc<str>,
    /// How long it must stay unchanged before it is checked.
    pub delay: Duration,
}

/// What the main loop tells the checker.
#[derive(Debug)]
pub enum Order {
    /// Check this document (replacing any earlier text of it not yet checked).
    Check(Job),
    /// The document was closed: check it no more and clear its diagnostics.
    Forget(String),
}

/// What the checker tells the main loop.
#[derive(Debug, Clone)]
pub struct Checked {
    /// The document.
    pub uri: String,
    /// The version checked.
    pub version: i32,
    /// What was found.
    pub check: Arc<Check>,
}

/// The checker thread and the way to reach it.
pub struct Checker {
    orders: Sender<Order>,
    thread: Option<JoinHandle<()>>,
}

impl Checker {
    /// Starts the checker: diagnostics go to `client`, results to `results`.
    pub fn start(client: Sender<Message>, results: Sender<Checked>, encoding: Encoding) -> std::io::Result<Checker> {
        let (orders, inbox) = crossbeam_channel::unbounded();
        let thread = std::thread::Builder::new()
            .name("minirt-lsp-checker".to_string())
            .spawn(move || run(&inbox, &client, &results, encoding))?;
        Ok(Checker {
            orders,
            thread: Some(thread),
        })
    }

    /// Gives the checker an order (lost if the thread has ended).
    pub fn order(&self, order: Order) {
        let _ = self.orders.send(order);
    }

    /// Stops the thread once the order being carried out (if any) is done.
    pub fn stop(mut self) {
        let (orders, _) = crossbeam_channel::unbounded();
        drop(std::mem::replace(&mut self.orders, orders));
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// The checker's loop, until the main loop drops its end of `inbox`.
fn run(inbox: &Receiver<Order>, client: &Sender<Message>, results: &Sender<Checked>, encoding: Encoding) {
    let mut pending: HashMap<String, (Job, Instant)> = HashMap::new();
    let mut models: HashMap<String, BTreeSet<String>> = HashMap::new();
    loop {
        let next_due = pending.values().map(|(_, due)| *due).min();
        let order = match next_due {
            Some(due) => inbox.recv_timeout(due.saturating_duration_since(Instant::now())),
            None => inbox.recv().map_err(|_| RecvTimeoutError::Disconnected),
        };
        match order {
            Ok(Order::Check(job)) => {
                let due = Instant::now() + job.delay;
                pending.insert(job.uri.clone(), (job, due));
            }
            Ok(Order::Forget(uri)) => {
                pending.remove(&uri);
                let stale = models.remove(&uri).unwrap_or_default();
                publish(client, &uri, None, Vec::new());
                for model in stale {
                    publish(client, &model, None, Vec::new());
                }
            }
            Err(RecvTimeoutError::Timeout) => {
                let now = Instant::now();
                let due: Vec<String> = pending
                    .iter()
                    .filter(|(_, (_, at))| *at <= now)
                    .map(|(uri, _)| uri.clone())
                    .collect();
                for uri in due {
                    if let Some((job, _)) = pending.remove(&uri) {
                        let (checked, published) = carry_out(&job, encoding);
                        let previous = models.remove(&job.uri).unwrap_or_default();
                        send(client, results, &job, checked, published, &previous, &mut models);
                    }
                }
            }
            Err(RecvTimeoutError::Disconnected) => return,
        }
    }
}

/// Checks one document.
fn carry_out(job: &Job, encoding: Encoding) -> (Checked, Published) {
    let loader = match &job.path {
        Some(path) => FileLoader::for_scene_file(path),
        None => FileLoader::default(),
    };
    let found = check(&job.text, job.path.as_deref(), &loader);
    let index = LineIndex::new(&job.text);
    let place = Place {
        uri: &job.uri,
        text: &job.text,
        index: &index,
        encoding,
    };
    let published = convert(&found, &place);
    let checked = Checked {
        uri: job.uri.clone(),
        version: job.version,
        check: Arc::new(found),
    };
    (checked, published)
}

/// Publishes a document's diagnostics, its models', and clears those of
/// models it no longer has problems in.
fn send(
    client: &Sender<Message>,
    results: &Sender<Checked>,
    job: &Job,
    checked: Checked,
    published: Published,
    previous: &BTreeSet<String>,
    models: &mut HashMap<String, BTreeSet<String>>,
) {
    publish(client, &job.uri, Some(job.version), published.scene);
    let mut now = BTreeSet::new();
    for (model, diagnostics) in published.others {
        publish(client, &model, None, diagnostics);
        now.insert(model);
    }
    for model in previous.difference(&now) {
        publish(client, model, None, Vec::new());
    }
    models.insert(job.uri.clone(), now);
    let _ = results.send(checked);
}

/// Sends one `textDocument/publishDiagnostics` (dropped if the client has gone).
fn publish(client: &Sender<Message>, uri: &str, version: Option<i32>, diagnostics: Vec<lsp_types::Diagnostic>) {
    let params = PublishDiagnosticsParams {
        uri: parse_uri(uri),
        diagnostics,
        version,
    };
    let notification = Notification::new(PublishDiagnostics::METHOD.to_string(), params);
    let _ = client.send(Message::Notification(notification));
}

#[cfg(test)]
mod tests {
    use super::*;

    fn job(text: &str, version: i32, delay_ms: u64) -> Job {
        Job {
            uri: "untitled:a".to_string(),
            path: None,
            version,
            text: Arc::from(text),
            delay: Duration::from_millis(delay_ms),
        }
    }

    fn published(message: &Message) -> Option<PublishDiagnosticsParams> {
        match message {
            Message::Notification(n) => serde_json::from_value(n.params.clone()).ok(),
            _ => None,
        }
    }

    #[test]
    fn only_the_latest_text_is_checked_after_its_delay() {
        let (client, from_checker) = crossbeam_channel::unbounded();
        let (results, checked) = crossbeam_channel::unbounded();
        let checker = Checker::start(client, results, Encoding::Utf16).expect("a thread");
        let started = Instant::now();
        checker.order(Order::Check(job("sph 1\n", 1, 300)));
        checker.order(Order::Check(job("sp 1\n", 2, 100)));
        let first = from_checker.recv_timeout(Duration::from_secs(10)).expect("published");
        assert!(started.elapsed() >= Duration::from_millis(100));
        let params = published(&first).expect("diagnostics");
        assert_eq!(params.version, Some(2), "version 1 was replaced before it was due");
        assert!(params.diagnostics.iter().all(|d| !d.message.contains("`sph`")));
        assert_eq!(
            checked.recv_timeout(Duration::from_secs(10)).map(|c| c.version).ok(),
            Some(2)
        );
        checker.order(Order::Forget("untitled:a".to_string()));
        let cleared = from_checker.recv_timeout(Duration::from_secs(10)).expect("cleared");
        assert_eq!(published(&cleared).map(|p| p.diagnostics.len()), Some(0));
        checker.stop();
    }
}
