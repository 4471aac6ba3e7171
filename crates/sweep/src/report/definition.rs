//! The Definition section: the definition as stored in `sweep.json`, with its
//! fingerprint.

use super::html::esc;
use super::Page;
use std::fmt::Write;

impl Page<'_> {
    pub(super) fn definition(&self, b: &mut String) {
        let json = serde_json::to_string_pretty(&self.expanded.def)
            .expect("a definition always serialises");
        let _ = writeln!(
            b,
            "<h2 id=\"definition\">Definition</h2>\n<p class=\"note\">As stored in <code>sweep.json</code>; its fingerprint is <code>{}</code>.</p>\n<pre>{}</pre>",
            esc(&self.expanded.fingerprint),
            esc(&json)
        );
    }
}
