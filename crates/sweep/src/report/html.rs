//! The HTML vocabulary of the report: escaping, numbers as text, tables, the page frame
//! and its style sheet.
//!
//! Owns how things look (one inline style sheet, no script, no outside resource) and
//! nothing of what the report says: [`super`] decides the content.

use std::fmt::Write;

/// Standard base64 (RFC 4648, with padding): how a GIF goes into a `data:` URI.
pub fn base64(bytes: &[u8]) -> String {
    const ABC: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(ABC[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// Text with `&`, `<`, `>`, `"` and `'` escaped, safe inside elements and quoted attributes.
pub fn esc(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

pub use crate::quote::{num, pm};

/// One table cell: its HTML content and whether it holds a number (right-aligned).
pub struct Cell {
    /// Escaped HTML.
    pub html: String,
    /// Right-align as a number.
    pub numeric: bool,
}

impl Cell {
    /// A text cell (escaped).
    pub fn text(t: &str) -> Cell {
        Cell {
            html: esc(t),
            numeric: false,
        }
    }

    /// A number cell (already formatted, escaped here).
    pub fn number(t: &str) -> Cell {
        Cell {
            html: esc(t),
            numeric: true,
        }
    }

    /// A cell of code (monospace).
    pub fn code(t: &str) -> Cell {
        Cell {
            html: format!("<code>{}</code>", esc(t)),
            numeric: false,
        }
    }
}

/// A table with a header row; `class` is added to the table element.
pub fn table(class: &str, header: &[&str], rows: &[Vec<Cell>]) -> String {
    let mut out = format!(
        "<div class=\"scroll\"><table class=\"{}\">\n<thead><tr>",
        esc(class)
    );
    for h in header {
        let _ = write!(out, "<th>{}</th>", esc(h));
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for row in rows {
        out.push_str("<tr>");
        for c in row {
            if c.numeric {
                let _ = write!(out, "<td class=\"n\">{}</td>", c.html);
            } else {
                let _ = write!(out, "<td>{}</td>", c.html);
            }
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody></table></div>\n");
    out
}

/// The whole page around `body` (already HTML).
pub fn page(title: &str, body: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{}</title>\n<style>\n{STYLE}</style>\n</head>\n<body>\n<main>\n{body}</main>\n</body>\n</html>\n",
        esc(title)
    )
}

/// The style sheet: readable type, tables with aligned figures, figures that fit the page.
const STYLE: &str = r#"
:root { --ink: #1d2330; --muted: #5b6474; --rule: #d9dde5; --band: #f4f6f9; --accent: #1f77b4; }
* { box-sizing: border-box; }
body { margin: 0; color: var(--ink); background: #fff;
  font: 15px/1.5 system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif; }
main { max-width: 1120px; margin: 0 auto; padding: 24px 28px 64px; }
h1 { font-size: 28px; margin: 8px 0 4px; }
h1 code, h3 code { font-size: inherit; }
h2 { font-size: 21px; margin: 40px 0 10px; padding-bottom: 4px; border-bottom: 2px solid var(--rule); }
h3 { font-size: 17px; margin: 24px 0 8px; }
p.lead { color: var(--muted); margin: 0 0 16px; max-width: 80ch; }
code, pre { font-family: "DejaVu Sans Mono", ui-monospace, monospace; font-size: 13px; }
pre { background: var(--band); border: 1px solid var(--rule); border-radius: 6px; padding: 12px;
  overflow-x: auto; max-height: 480px; }
nav { margin: 12px 0 8px; display: flex; flex-wrap: wrap; gap: 6px 18px; }
nav a { color: var(--accent); text-decoration: none; }
nav a:hover { text-decoration: underline; }
dl.facts { display: grid; grid-template-columns: max-content 1fr; gap: 4px 18px; margin: 12px 0; }
dl.facts dt { color: var(--muted); }
dl.facts dd { margin: 0; overflow-wrap: anywhere; }
div.scroll { overflow-x: auto; margin: 8px 0 16px; }
table { border-collapse: collapse; font-variant-numeric: tabular-nums; font-size: 14px; }
th, td { padding: 4px 10px; border-bottom: 1px solid var(--rule); text-align: left; vertical-align: top; }
th { background: var(--band); font-weight: 600; white-space: nowrap; position: sticky; top: 0; }
td.n { text-align: right; white-space: nowrap; }
tbody tr:nth-child(even) { background: #fafbfc; }
tr.bad td { background: #fdecea; }
.flagged { color: var(--muted); }
.state-done { color: #2c7a3b; }
.state-failed { color: #b3261e; font-weight: 600; }
.state-interrupted { color: #9a6700; }
.state-pending { color: var(--muted); }
.note { color: var(--muted); font-size: 14px; }
figure { margin: 16px 0 24px; }
figure svg { display: block; width: 100%; height: auto; border: 1px solid var(--rule); border-radius: 6px; }
figcaption { color: var(--muted); font-size: 13px; margin-top: 4px; }
div.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(340px, 1fr)); gap: 0 18px; }
details > summary { cursor: pointer; color: var(--accent); margin: 8px 0; }
"#;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaping_covers_markup_and_quotes() {
        assert_eq!(
            esc(r#"<a href="x">Tom & 'Jerry'</a>"#),
            "&lt;a href=&quot;x&quot;&gt;Tom &amp; &#39;Jerry&#39;&lt;/a&gt;"
        );
    }

    #[test]
    fn base64_matches_the_rfc_vectors() {
        // RFC 4648, section 10.
        let cases = [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ];
        for (plain, coded) in cases {
            assert_eq!(base64(plain.as_bytes()), coded, "{plain:?}");
        }
        assert_eq!(base64(&[0xff, 0xfe, 0xfd]), "//79");
    }

    #[test]
    fn a_table_escapes_cells_and_aligns_numbers() {
        let t = table(
            "t",
            &["a<b", "n"],
            &[vec![Cell::text("x&y"), Cell::number("1.5")]],
        );
        assert!(t.contains("<th>a&lt;b</th>") && t.contains("<td>x&amp;y</td>"));
        assert!(t.contains("<td class=\"n\">1.5</td>"));
    }
}
