//! Decoding of `fmuResourceLocation` (the URI of the FMU's `resources` folder).

use std::path::PathBuf;

/// The local path of a resource-location URI.
///
/// Accepted: `file:/path`, `file:///path` and `file://localhost/path` (the scheme and
/// `localhost` case-insensitively), with percent-encoded bytes (`%20`) decoded; an empty
/// location means "no resources" (`Ok(None)`). Anything else (another scheme, a remote host,
/// a malformed `%` escape, a relative path) is an `Err` with the reason.
pub fn resource_dir_from_uri(uri: &str) -> Result<Option<PathBuf>, String> {
    let uri = uri.trim();
    if uri.is_empty() {
        return Ok(None);
    }
    let scheme_end = uri
        .find(':')
        .ok_or_else(|| format!("'{uri}' is not a URI (no scheme)"))?;
    if !uri[..scheme_end].eq_ignore_ascii_case("file") {
        return Err(format!("'{uri}' is not a file: URI"));
    }
    let rest = &uri[scheme_end + 1..];
    let path = if let Some(after) = rest.strip_prefix("//") {
        // authority: empty or localhost
        let slash = after.find('/').unwrap_or(after.len());
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!("'{uri}' names the remote host '{host}'"));
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("'{uri}' does not hold an absolute path"));
    }
    // a query or fragment is not part of the path
    let path = path.split(['?', '#']).next().unwrap_or(path);
    let bytes = percent_decode(path).map_err(|e| format!("'{uri}': {e}"))?;
    Ok(Some(bytes_to_path(bytes)?))
}

fn percent_decode(s: &str) -> Result<Vec<u8>, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("malformed percent escape at byte {i}"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Ok(out)
}

#[cfg(unix)]
fn bytes_to_path(bytes: Vec<u8>) -> Result<PathBuf, String> {
    use std::os::unix::ffi::OsStringExt;
    Ok(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
}

#[cfg(not(unix))]
fn bytes_to_path(bytes: Vec<u8>) -> Result<PathBuf, String> {
    let s = String::from_utf8(bytes).map_err(|_| "the path is not UTF-8".to_string())?;
    // file:///C:/dir -> C:/dir
    let s = match s.as_bytes() {
        [b'/', d, b':', ..] if d.is_ascii_alphabetic() => s[1..].to_string(),
        _ => s,
    };
    Ok(PathBuf::from(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok(u: &str) -> PathBuf {
        resource_dir_from_uri(u).unwrap().unwrap()
    }

    #[test]
    fn accepted_forms() {
        assert_eq!(
            ok("file:/tmp/a b/resources"),
            PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(
            ok("file:///tmp/x/resources/"),
            PathBuf::from("/tmp/x/resources/")
        );
        assert_eq!(ok("file://localhost/tmp/x"), PathBuf::from("/tmp/x"));
        assert_eq!(ok("FILE://LocalHost/tmp/x"), PathBuf::from("/tmp/x"));
        assert_eq!(
            ok("file:///tmp/with%20space/%C3%A4"),
            PathBuf::from("/tmp/with space/ä")
        );
        assert_eq!(ok("file:/tmp/%25percent"), PathBuf::from("/tmp/%percent"));
        assert_eq!(resource_dir_from_uri(""), Ok(None));
        assert_eq!(resource_dir_from_uri("  "), Ok(None));
    }

    #[test]
    fn rejected_forms() {
        for bad in [
            "http://example.org/x",
            "file://server/share",
            "file:relative/path",
            "/just/a/path",
            "file:///bad%2",
            "file:///bad%zz",
        ] {
            assert!(
                resource_dir_from_uri(bad).is_err(),
                "{bad} should be rejected"
            );
        }
    }
}
