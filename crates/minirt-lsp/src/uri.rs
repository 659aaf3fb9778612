//! `file:` URIs and paths: the document a client names, as a path on this
//! machine (for finding its textures and models, and its folder's files),
//! and a model file's path as a URI (for diagnostics pointing into it).
//! Other schemes (`untitled:`) have no path.

use std::path::{Path, PathBuf};

/// The value of a hexadecimal digit.
fn hex(byte: u8) -> Option<u8> {
    match byte {
        b'0'..=b'9' => Some(byte - b'0'),
        b'a'..=b'f' => Some(byte - b'a' + 10),
        b'A'..=b'F' => Some(byte - b'A' + 10),
        _ => None,
    }
}

/// `text` with its `%XX` escapes decoded, or `None` when the result is not UTF-8.
fn percent_decoded(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut at = 0;
    while at < bytes.len() {
        let escaped = match (bytes[at], bytes.get(at + 1), bytes.get(at + 2)) {
            (b'%', Some(&high), Some(&low)) => hex(high).zip(hex(low)).map(|(h, l)| h * 16 + l),
            _ => None,
        };
        match escaped {
            Some(byte) => {
                out.push(byte);
                at += 3;
            }
            None => {
                out.push(bytes[at]);
                at += 1;
            }
        }
    }
    String::from_utf8(out).ok()
}

/// The path of a `file:` URI (`file:///home/a/b%20c.rt` → `/home/a/b c.rt`;
/// on Windows `file:///C:/x.rt` → `C:/x.rt`), or `None` for another scheme.
pub fn to_path(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file://")?;
    let rest = rest.split(['?', '#']).next().unwrap_or(rest);
    // `file://host/path`: only an empty host or `localhost` is this machine.
    let path = match rest.find('/') {
        Some(0) => rest,
        Some(at) if &rest[..at] == "localhost" => &rest[at..],
        _ => return None,
    };
    let decoded = percent_decoded(path)?;
    let windows_drive = decoded.len() >= 3 && decoded.as_bytes()[2] == b':' && cfg!(windows);
    let decoded = if windows_drive {
        decoded[1..].to_string()
    } else {
        decoded
    };
    Some(PathBuf::from(decoded))
}

/// The `file:` URI of an absolute `path` (made absolute against the working
/// directory when it is not), with every byte outside the unreserved set escaped.
pub fn from_path(path: &Path) -> String {
    let absolute = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir().map_or_else(|_| path.to_path_buf(), |dir| dir.join(path))
    };
    let text = absolute.to_string_lossy().replace('\\', "/");
    let mut uri = String::from("file://");
    if !text.starts_with('/') {
        uri.push('/');
    }
    for byte in text.bytes() {
        match byte {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' | b':' => {
                uri.push(char::from(byte))
            }
            _ => uri.push_str(&format!("%{byte:02X}")),
        }
    }
    uri
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris_become_paths() {
        assert_eq!(
            to_path("file:///home/a/b%20c.rt"),
            Some(PathBuf::from("/home/a/b c.rt"))
        );
        assert_eq!(to_path("file://localhost/x/y.rt"), Some(PathBuf::from("/x/y.rt")));
        assert_eq!(to_path("file:///caf%C3%A9.rt"), Some(PathBuf::from("/café.rt")));
        assert_eq!(to_path("file:///bad%ff.rt"), None, "not UTF-8");
        assert_eq!(to_path("file:///100%.rt"), Some(PathBuf::from("/100%.rt")));
        assert_eq!(to_path("untitled:Untitled-1"), None);
        assert_eq!(to_path("file://server/share/x.rt"), None);
    }

    #[test]
    fn paths_become_file_uris_and_back() {
        let path = Path::new("/tmp/models dir/bunny+1é.obj");
        let uri = from_path(path);
        assert_eq!(uri, "file:///tmp/models%20dir/bunny%2B1%C3%A9.obj");
        assert_eq!(to_path(&uri).as_deref(), Some(path));
    }
}
