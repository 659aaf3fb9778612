//! Standard input and output as a [`Connection`]: one thread reads
//! messages from stdin (until its end, a malformed message, or `exit`), one
//! writes them to stdout (until every sender is gone). Unlike
//! `lsp_server::Connection::stdio`, [`Stdio::join`] waits for the writer
//! even when the reader failed, so the last answers reach the client
//! before the process ends.

use lsp_server::{Connection, Message};
use std::io;
use std::thread::JoinHandle;

/// The two threads of a stdio connection.
pub struct Stdio {
    reader: JoinHandle<io::Result<()>>,
    writer: JoinHandle<io::Result<()>>,
}

/// A connection over stdin and stdout, and its threads.
pub fn stdio() -> io::Result<(Connection, Stdio)> {
    let (to_client, outbox) = crossbeam_channel::unbounded::<Message>();
    let (inbox, from_client) = crossbeam_channel::unbounded::<Message>();
    let writer = std::thread::Builder::new()
        .name("minirt-lsp-writer".to_string())
        .spawn(move || {
            let stdout = io::stdout();
            let mut stdout = stdout.lock();
            for message in outbox {
                message.write(&mut stdout)?;
            }
            Ok(())
        })?;
    let reader = std::thread::Builder::new()
        .name("minirt-lsp-reader".to_string())
        .spawn(move || {
            let stdin = io::stdin();
            let mut stdin = stdin.lock();
            while let Some(message) = Message::read(&mut stdin)? {
                let exit = matches!(&message, Message::Notification(n) if n.method == "exit");
                if inbox.send(message).is_err() || exit {
                    break;
                }
            }
            Ok(())
        })?;
    let connection = Connection {
        sender: to_client,
        receiver: from_client,
    };
    Ok((connection, Stdio { reader, writer }))
}

impl Stdio {
    /// Waits for both threads (drop the connection first): the reader's
    /// error if it failed, else the writer's.
    pub fn join(self) -> io::Result<()> {
        let read = self
            .reader
            .join()
            .unwrap_or_else(|_| Err(io::Error::other("the reader stopped")));
        let written = self
            .writer
            .join()
            .unwrap_or_else(|_| Err(io::Error::other("the writer stopped")));
        read.and(written)
    }
}
