//! Size and depth limits on every text input (docs/limits.md): a file is
//! read through [`read_text`], which stops at [`MAX_FILE_BYTES`] instead of
//! growing without bound (`/dev/zero`), and TOML and XML nesting is
//! measured by [`toml_depth`] / [`xml_depth`] before a recursive parser sees
//! it, so that a file nested 20,000 levels deep is an error, not a stack
//! overflow.

use std::io::Read;
use std::path::Path;

/// Largest text file saen reads (task, scenario, hand description, URDF,
/// touch settings, frame and request JSON): 16 MiB.
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// Deepest nesting of arrays and tables in a TOML file (saen's own files
/// need 5).
pub const MAX_TOML_DEPTH: usize = 64;

/// Deepest element nesting in a URDF (a URDF needs 5).
pub const MAX_XML_DEPTH: usize = 64;

/// Reads a UTF-8 text file of at most `limit` bytes; a longer file (or an
/// endless one) is an [`std::io::ErrorKind::FileTooLarge`] error after
/// reading `limit + 1` bytes.
pub fn read_text_limited(path: &Path, limit: u64) -> std::io::Result<String> {
    let file = std::fs::File::open(path)?;
    let mut bytes = Vec::new();
    file.take(limit.saturating_add(1)).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(std::io::Error::new(
            std::io::ErrorKind::FileTooLarge,
            format!("larger than the limit of {limit} bytes"),
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("not UTF-8 text (byte {})", e.utf8_error().valid_up_to()),
        )
    })
}

/// [`read_text_limited`] at [`MAX_FILE_BYTES`].
pub fn read_text(path: &Path) -> std::io::Result<String> {
    read_text_limited(path, MAX_FILE_BYTES)
}

/// Where TOML nesting first goes deeper than `max`: the byte offset of the
/// bracket that does it. Strings and comments are skipped; the scan is
/// linear and needs no stack.
pub fn toml_depth(text: &str, max: usize) -> Option<usize> {
    let b = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'#' => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            q @ (b'"' | b'\'') => {
                let triple = b[i..].starts_with(if q == b'"' { b"\"\"\"" } else { b"'''" });
                i += if triple { 3 } else { 1 };
                while i < b.len() {
                    if q == b'"' && b[i] == b'\\' {
                        i += 2;
                        continue;
                    }
                    if !triple && b[i] == b'\n' {
                        break;
                    }
                    if b[i] == q && (!triple || b[i..].starts_with(&[q, q, q])) {
                        i += if triple { 2 } else { 0 };
                        break;
                    }
                    i += 1;
                }
            }
            b'[' | b'{' => {
                depth += 1;
                if depth > max {
                    return Some(i);
                }
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        i += 1;
    }
    None
}

/// Where XML element nesting first goes deeper than `max`: the byte offset
/// of the element that does it. Comments, declarations, CDATA and quoted
/// attribute values are skipped.
pub fn xml_depth(text: &str, max: usize) -> Option<usize> {
    let b = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    let skip_to = |from: usize, end: &[u8]| -> usize {
        text[from..]
            .find(std::str::from_utf8(end).unwrap_or(">"))
            .map_or(b.len(), |k| from + k + end.len())
    };
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            i = skip_to(i, b"-->");
        } else if rest.starts_with(b"<![CDATA[") {
            i = skip_to(i, b"]]>");
        } else if rest.starts_with(b"<?") || rest.starts_with(b"<!") {
            i = skip_to(i, b">");
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i = skip_to(i, b">");
        } else {
            let start = i;
            let mut quote = None;
            i += 1;
            while i < b.len() {
                match (quote, b[i]) {
                    (Some(q), c) if c == q => quote = None,
                    (None, c @ (b'"' | b'\'')) => quote = Some(c),
                    (None, b'>') => break,
                    _ => {}
                }
                i += 1;
            }
            let self_closing = i > 0 && i < b.len() && b[i - 1] == b'/';
            if !self_closing {
                depth += 1;
                if depth > max {
                    return Some(start);
                }
            }
            i += 1;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toml_depth_counts_brackets_outside_strings_and_comments() {
        assert_eq!(toml_depth("a = [[1], {b = [2]}]", 3), None);
        assert_eq!(toml_depth("a = [[[1]]]", 2), Some(6));
        assert_eq!(toml_depth("a = \"[[[[\" # [[[[\nb = '[[[['", 1), None);
        assert_eq!(toml_depth("a = \"\"\"[[\n[[\"\"\"\nb = [1]", 1), None);
        assert_eq!(toml_depth("a = \"\\\"[[\"", 1), None);
        let deep = format!("a = {}1{}", "[".repeat(20_000), "]".repeat(20_000));
        assert_eq!(toml_depth(&deep, MAX_TOML_DEPTH), Some(4 + MAX_TOML_DEPTH));
    }

    #[test]
    fn xml_depth_counts_open_elements() {
        let urdf = "<?xml version=\"1.0\"?><!-- <a><a> --><robot name=\"r>\"><link name=\"a\"><visual/></link></robot>";
        assert_eq!(xml_depth(urdf, 2), None);
        assert!(xml_depth(urdf, 1).is_some());
        let deep = format!(
            "<robot>{}{}</robot>",
            "<a>".repeat(20_000),
            "</a>".repeat(20_000)
        );
        assert_eq!(
            xml_depth(&deep, MAX_XML_DEPTH),
            Some(7 + 3 * (MAX_XML_DEPTH - 1))
        );
    }

    #[test]
    fn read_text_stops_at_the_limit() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("big.txt");
        std::fs::write(&p, "x".repeat(100)).unwrap();
        assert!(read_text_limited(&p, 100).is_ok());
        let e = read_text_limited(&p, 99).unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::FileTooLarge);
        #[cfg(unix)]
        {
            let e = read_text_limited(Path::new("/dev/zero"), 1000).unwrap_err();
            assert_eq!(e.kind(), std::io::ErrorKind::FileTooLarge);
        }
    }
}
