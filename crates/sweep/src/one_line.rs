//! Error text as one line: what every message of the binary, every failure record and
//! every row of `sweep status` shows.
//!
//! HDF5's messages embed newlines and a dozen diagnostic fields ("… file write failed:
//! time = …⏎, filename = …, errno = 28, error message = 'No space left on device', buf =
//! 0x…"). [`hdf5_brief`] keeps the operation and its cause (the errno's text);
//! [`flatten`] joins any other multi-line text. The full text stays in the error value:
//! `sweep --verbose` prints it. Owns only wording, no error types.

/// `text` with its lines joined by "; " and runs of whitespace collapsed.
pub fn flatten(text: &str) -> String {
    text.lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join("; ")
}

/// A library error of HDF5 as one short line: the operation up to its diagnostic fields,
/// then the system's own words and errno where the library quotes them.
pub fn hdf5_brief(text: &str) -> String {
    let flat = flatten(text);
    let head = match flat.find(": time = ") {
        Some(i) => &flat[..i],
        None => return flat,
    };
    let field = |name: &str| {
        let at = flat.find(&format!("{name} = "))? + name.len() + 3;
        let rest = &flat[at..];
        let value = match rest.strip_prefix('\'') {
            Some(q) => &q[..q.find('\'')?],
            None => rest.split([',', ';']).next()?,
        };
        Some(value.trim().to_string())
    };
    match (field("error message"), field("errno")) {
        (Some(m), Some(n)) => format!("{head}: {m} (errno {n})"),
        (Some(m), None) => format!("{head}: {m}"),
        _ => head.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The text HDF5 gave on a full tmpfs (`sweep run` into a 300 kB mount).
    const DISK_FULL: &str = "H5Dwrite(): can't write data: file write failed: time = Thu \
        Dec 24 17:40:28 2026\n, filename = '/tmp/tiny/q/jobs/.587e.h5.tmp-23984', file \
        descriptor = 4, errno = 28, error message = 'No space left on device', buf = \
        0x7fd6d90459e0, total write size = 74176, bytes this sub-write = 74176, bytes \
        actually written = 18446744073709551615, offset = 0";

    #[test]
    fn a_disk_full_error_keeps_the_operation_and_the_cause_on_one_line() {
        assert_eq!(
            hdf5_brief(DISK_FULL),
            "H5Dwrite(): can't write data: file write failed: No space left on device \
             (errno 28)"
        );
    }

    #[test]
    fn other_text_is_joined_not_cut() {
        assert_eq!(
            hdf5_brief("unable to open file\n  (no such file)"),
            "unable to open file; (no such file)"
        );
        assert_eq!(flatten("a\n\n  b   c\n"), "a; b c");
        assert!(!flatten(DISK_FULL).contains('\n'));
    }
}
