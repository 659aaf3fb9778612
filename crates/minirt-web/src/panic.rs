//! A panic's message, kept for the page. On `wasm32-unknown-unknown` a
//! panic aborts: the call traps and the page sees a `RuntimeError` without
//! the reason. The hook installed by [`install`] writes the message here
//! first, so the page can read it ([`message`]) and show it before it
//! replaces the worker. The library does not panic on user input; this is
//! the net under a bug.

use std::cell::RefCell;

thread_local! {
    static LAST: RefCell<String> = const { RefCell::new(String::new()) };
}

/// Installs the hook that records panic messages (once per instance is enough).
pub fn install() {
    std::panic::set_hook(Box::new(|info| {
        let text = info.to_string();
        // `try_borrow_mut`: a panic while the message is being read keeps the old one.
        LAST.with(|last| {
            if let Ok(mut last) = last.try_borrow_mut() {
                *last = text;
            }
        });
    }));
}

/// The message of the last panic, empty when there was none.
pub fn message() -> String {
    LAST.with(|last| last.try_borrow().map(|text| text.clone()).unwrap_or_default())
}
