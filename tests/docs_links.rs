//! Every relative link of the documentation resolves: in README.md, BENCHMARKS.md and every
//! `docs/**/*.md`, each Markdown link `[text](path#anchor)` (images and reference
//! definitions `[ref]: path` too) and each `<a href>` / `<img src>` must name a file or
//! directory that exists, relative to the page, and an anchor must name a heading of the
//! target page (GitHub's slugs) or an explicit `<a id>` / `<a name>` in it. Links to
//! `http(s)://` and `mailto:` are not followed; links inside fenced code blocks and inline
//! code are not links. Every broken link is reported at once, as `file:line: link: why`.
//!
//! Not handled, because the pages do not use them: setext headings (`===` / `---`
//! underlines) and indented code blocks.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Component, Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap()
}

/// GitHub's anchor for a heading's text: lowercase; every character that is not
/// alphanumeric, a space, a hyphen or an underscore dropped; each space a hyphen. Inline
/// markup is reduced to its text first: outside code spans a link to its text and HTML
/// tags dropped; inside them everything kept (`<id>` in code is text); backticks and
/// emphasis marks then fall to the character rule.
fn slug(heading: &str) -> String {
    let blanked = blank_code_spans(heading);
    let mut text = String::new();
    let mut prose = String::new();
    for (raw, b) in heading.chars().zip(blanked.chars()) {
        if raw != b || raw == '`' {
            // Inside a code span: flush the prose before it, keep the code as it is.
            if !prose.is_empty() {
                text.push_str(&strip_tags(&strip_links(&prose)));
                prose.clear();
            }
            text.push(raw);
        } else {
            prose.push(raw);
        }
    }
    text.push_str(&strip_tags(&strip_links(&prose)));
    text.trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            '-' | '_' => Some(c),
            c if c.is_alphanumeric() => Some(c),
            _ => None,
        })
        .collect()
}

/// `[text](target)` → `text`.
fn strip_links(s: &str) -> String {
    let mut out = String::new();
    let mut rest = s;
    while let Some(open) = rest.find('[') {
        let Some(close) = rest[open..].find("](").map(|i| open + i) else {
            break;
        };
        let Some(end) = rest[close..].find(')').map(|i| close + i) else {
            break;
        };
        out.push_str(&rest[..open]);
        out.push_str(&rest[open + 1..close]);
        rest = &rest[end + 1..];
    }
    out.push_str(rest);
    out
}

/// `a <b>c</b>` → `a c`; a `<` that opens no tag (`a < b`) stays.
fn strip_tags(s: &str) -> String {
    let mut out = String::new();
    let mut rest = s;
    while let Some(i) = rest.find('<') {
        let after = &rest[i + 1..];
        let opens = after.starts_with(|c: char| c.is_ascii_alphabetic() || c == '/');
        match after.find('>') {
            Some(end) if opens => {
                out.push_str(&rest[..i]);
                rest = &after[end + 1..];
            }
            _ => {
                out.push_str(&rest[..=i]);
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// The line with every inline code span blanked out (a backtick run opens a span that the
/// next run of the same length closes; an unclosed run is literal text).
fn blank_code_spans(line: &str) -> String {
    let chars: Vec<char> = line.chars().collect();
    let mut out = chars.clone();
    let mut i = 0;
    while i < chars.len() {
        if chars[i] != '`' {
            i += 1;
            continue;
        }
        let run = chars[i..].iter().take_while(|&&c| c == '`').count();
        let mut j = i + run;
        let mut closed = None;
        while j < chars.len() {
            if chars[j] == '`' {
                let r = chars[j..].iter().take_while(|&&c| c == '`').count();
                if r == run {
                    closed = Some(j + r);
                    break;
                }
                j += r;
            } else {
                j += 1;
            }
        }
        match closed {
            Some(end) => {
                for c in &mut out[i..end] {
                    *c = ' ';
                }
                i = end;
            }
            None => i += run,
        }
    }
    out.into_iter().collect()
}

/// A page's lines outside fenced code blocks: their line numbers (1-based), the line as
/// written and the line with its inline code blanked out.
fn prose_lines(text: &str) -> Vec<(usize, String, String)> {
    let mut out = Vec::new();
    let mut fence: Option<(char, usize)> = None;
    for (n, line) in text.lines().enumerate() {
        let trimmed = line.trim_start();
        let indent = line.len() - trimmed.len();
        let marker = trimmed.chars().next().filter(|c| *c == '`' || *c == '~');
        let run = marker.map_or(0, |m| trimmed.chars().take_while(|&c| c == m).count());
        match fence {
            Some((m, len)) => {
                if marker == Some(m) && run >= len && trimmed[run..].trim().is_empty() {
                    fence = None;
                }
            }
            None if indent <= 3 && run >= 3 => fence = Some((marker.unwrap(), run)),
            None => out.push((n + 1, line.to_string(), blank_code_spans(line))),
        }
    }
    out
}

/// The anchors a page defines: its headings' slugs (duplicates numbered `-1`, `-2`, … as
/// GitHub does) and every `<a id=…>` / `<a name=…>`.
fn anchors(text: &str) -> BTreeSet<String> {
    let mut seen: BTreeMap<String, usize> = BTreeMap::new();
    let mut out = BTreeSet::new();
    for (_, raw, line) in prose_lines(text) {
        for tag in tags(&line, "a") {
            for attr in ["id", "name"] {
                if let Some(v) = attribute(&tag, attr) {
                    out.insert(v);
                }
            }
        }
        let t = raw.trim_start();
        let hashes = t.chars().take_while(|&c| c == '#').count();
        if raw.len() - t.len() > 3
            || !(1..=6).contains(&hashes)
            || !(t[hashes..].is_empty() || t[hashes..].starts_with(' '))
        {
            continue;
        }
        // The heading's text, without a closing run of `#`.
        let body = t[hashes..].trim().trim_end_matches('#').trim_end();
        let base = slug(body);
        let n = seen.entry(base.clone()).or_insert(0);
        let anchor = if *n == 0 {
            base.clone()
        } else {
            format!("{base}-{n}")
        };
        *n += 1;
        out.insert(anchor);
    }
    out
}

/// Every `<name …>` tag of a line, as its text between `<` and `>`.
fn tags(line: &str, name: &str) -> Vec<String> {
    let mut out = Vec::new();
    let open = format!("<{name}");
    let mut rest = line;
    while let Some(i) = rest.find(&open) {
        let after = &rest[i + open.len()..];
        if after.starts_with(|c: char| c.is_whitespace()) {
            let end = after.find('>').unwrap_or(after.len());
            out.push(after[..end].to_string());
        }
        rest = after;
    }
    out
}

/// The value of `attr="…"` (or `'…'`) in a tag's text.
fn attribute(tag: &str, attr: &str) -> Option<String> {
    let mut rest = tag;
    while let Some(i) = rest.find(attr) {
        let before_ok = i == 0 || rest[..i].ends_with(char::is_whitespace);
        let after = rest[i + attr.len()..].trim_start();
        if before_ok {
            if let Some(v) = after.strip_prefix('=') {
                let v = v.trim_start();
                let q = v.chars().next()?;
                if q == '"' || q == '\'' {
                    let v = &v[1..];
                    return v.find(q).map(|e| v[..e].to_string());
                }
                return Some(v.split_whitespace().next()?.to_string());
            }
        }
        rest = &rest[i + attr.len()..];
    }
    None
}

/// The link targets of one prose line: Markdown inline links and images, reference
/// definitions, and the `href` / `src` of `<a>` and `<img>` tags.
fn targets(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let t = line.trim_start();
    if let Some(rest) = t.strip_prefix('[') {
        if let Some(close) = rest.find("]:") {
            if let Some(target) = rest[close + 2..].split_whitespace().next() {
                out.push(target.trim_matches(['<', '>']).to_string());
            }
        }
    }
    let mut rest = line;
    while let Some(i) = rest.find("](") {
        let after = &rest[i + 2..];
        // The target runs to the `)` that balances the `(`.
        let mut depth = 0usize;
        let mut end = after.len();
        for (k, c) in after.char_indices() {
            match c {
                '(' => depth += 1,
                ')' if depth == 0 => {
                    end = k;
                    break;
                }
                ')' => depth -= 1,
                _ => {}
            }
        }
        let inside = after[..end].trim();
        let target = if let Some(angled) = inside.strip_prefix('<') {
            angled.split('>').next().unwrap_or("").to_string()
        } else {
            inside.split_whitespace().next().unwrap_or("").to_string()
        };
        out.push(target);
        rest = &after[end.min(after.len())..];
    }
    for tag in tags(line, "a") {
        out.extend(attribute(&tag, "href"));
    }
    for tag in tags(line, "img") {
        out.extend(attribute(&tag, "src"));
    }
    out
}

/// `%20` and friends decoded.
fn percent_decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let hex = bytes
            .get(i + 1..i + 3)
            .and_then(|h| std::str::from_utf8(h).ok())
            .and_then(|h| u8::from_str_radix(h, 16).ok());
        match hex {
            Some(b) if bytes[i] == b'%' => {
                out.push(b);
                i += 3;
            }
            _ => {
                out.push(bytes[i]);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// `a/b/../c` → `a/c`, without touching the file system; `None` if it climbs above the
/// start.
fn normalise(path: &Path) -> Option<PathBuf> {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::ParentDir => {
                if !out.pop() {
                    return None;
                }
            }
            Component::CurDir => {}
            other => out.push(other),
        }
    }
    Some(out)
}

/// Why a link from `page` (relative to the repository) does not resolve, if it does not.
fn check(root: &Path, page: &Path, target: &str) -> Option<String> {
    if target.is_empty() {
        return Some("empty link".into());
    }
    let lower = target.to_ascii_lowercase();
    if lower.starts_with("http://") || lower.starts_with("https://") || lower.starts_with("mailto:")
    {
        return None;
    }
    if target.contains("://") {
        return Some("a scheme other than http(s) or mailto".into());
    }
    let (path, anchor) = match target.split_once('#') {
        Some((p, a)) => (p, Some(a)),
        None => (target, None),
    };
    let dest = if path.is_empty() {
        page.to_path_buf()
    } else if path.starts_with('/') {
        return Some(
            "an absolute path (GitHub resolves it against the site, not the repository)".into(),
        );
    } else {
        let joined = page
            .parent()
            .unwrap_or(Path::new(""))
            .join(percent_decode(path));
        match normalise(&joined) {
            Some(p) => p,
            None => return Some("points outside the repository".into()),
        }
    };
    let full = root.join(&dest);
    if !full.exists() {
        return Some(format!("{} does not exist", dest.display()));
    }
    let anchor = anchor?;
    if dest.extension().and_then(|e| e.to_str()) != Some("md") {
        return Some(format!(
            "an anchor into {}, which is not a Markdown page",
            dest.display()
        ));
    }
    let text = std::fs::read_to_string(&full).unwrap();
    let wanted = percent_decode(anchor).to_lowercase();
    if anchors(&text).contains(&wanted) {
        None
    } else {
        Some(format!(
            "{} has no heading or <a id> with anchor #{wanted}",
            dest.display()
        ))
    }
}

/// The pages whose links are checked, relative to the repository.
fn pages(root: &Path) -> Vec<PathBuf> {
    fn walk(dir: &Path, root: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, root, out);
            } else if p.extension().and_then(|e| e.to_str()) == Some("md") {
                out.push(p.strip_prefix(root).unwrap().to_path_buf());
            }
        }
    }
    let mut out = vec![PathBuf::from("README.md"), PathBuf::from("BENCHMARKS.md")];
    walk(&root.join("docs"), root, &mut out);
    out.sort();
    out
}

/// `file:line: link: why` for every broken link of `pages`.
fn broken(root: &Path, pages: &[PathBuf]) -> Vec<String> {
    let mut out = Vec::new();
    for page in pages {
        let text = std::fs::read_to_string(root.join(page)).unwrap();
        for (n, _, line) in prose_lines(&text) {
            for target in targets(&line) {
                if let Some(why) = check(root, page, &target) {
                    out.push(format!("{}:{n}: ({target}): {why}", page.display()));
                }
            }
        }
    }
    out
}

#[test]
fn every_relative_link_and_anchor_resolves() {
    let root = root();
    let pages = pages(&root);
    assert!(pages.len() > 5, "{pages:?}");
    let broken = broken(&root, &pages);
    assert!(
        broken.is_empty(),
        "{} broken links:\n{}",
        broken.len(),
        broken.join("\n")
    );
}

#[test]
fn slugs_follow_githubs_rule() {
    assert_eq!(slug("Install"), "install");
    assert_eq!(
        slug("Engine speed: `sweep bench` (or `sweep bench speed`)"),
        "engine-speed-sweep-bench-or-sweep-bench-speed"
    );
    assert_eq!(
        slug("Measured: `--medium` (converged reference, every knob, 25 t0 × 5 seeds)"),
        "measured---medium-converged-reference-every-knob-25-t0--5-seeds"
    );
    assert_eq!(
        slug("Drag interval Δt_d and kick scheme (earlier, ad hoc)"),
        "drag-interval-δt_d-and-kick-scheme-earlier-ad-hoc"
    );
    assert_eq!(
        slug("Starting from another job's final bed"),
        "starting-from-another-jobs-final-bed"
    );
    assert_eq!(slug("Bursts in q(t) (`bursts`)"), "bursts-in-qt-bursts");
    assert_eq!(
        slug("See [the model](model.md) <em>now</em>"),
        "see-the-model-now"
    );
    assert_eq!(slug("Job files: `jobs/<id>.h5`"), "job-files-jobsidh5");
    assert_eq!(slug("q < 1 and `x`"), "q--1-and-x");
}

#[test]
fn duplicate_headings_are_numbered_and_html_anchors_count() {
    let page = "# A\n## Usage\n### Usage\n```\n## Usage\n```\n## Usage\n<a id=\"here\"></a>\n<a name='there'>x</a>\n";
    let a = anchors(page);
    let want: BTreeSet<String> = ["a", "usage", "usage-1", "usage-2", "here", "there"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(a, want);
}

#[test]
fn links_in_code_are_not_links_and_every_kind_is_found() {
    let line = "see [a](x.md#b), `[c](nope.md)`, ![img](p.svg \"title\"), <img src=\"q.svg\"> and <a href='r.md'>r</a> [w](https://e.org)";
    assert_eq!(
        targets(&blank_code_spans(line)),
        ["x.md#b", "p.svg", "https://e.org", "r.md", "q.svg"]
    );
    let text = "one [a](a.md)\n```sh\n[b](b.md)\n```\n~~~\n[c](c.md)\n~~~\n``two [d](d.md)``\n[ref]: e.md\n";
    let found: Vec<String> = prose_lines(text)
        .into_iter()
        .flat_map(|(_, _, l)| targets(&l))
        .collect();
    assert_eq!(found, ["a.md", "e.md"]);
}

#[test]
fn a_broken_link_is_reported_with_its_place_and_reason() {
    let dir = std::env::temp_dir().join(format!("docs-links-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("docs")).unwrap();
    std::fs::write(dir.join("docs/b.md"), "# Title\n## Part `two`\n").unwrap();
    std::fs::write(
        dir.join("docs/a.md"),
        "[ok](b.md#part-two) [self](#top)\n\n<a id=\"top\"></a>\n[gone](c.md) [bad](b.md#part-three)\n[up](../../x.md) [web](http://x.org/#y)\n",
    )
    .unwrap();
    let mut got = broken(&dir, &[PathBuf::from("docs/a.md")]);
    got.sort();
    assert_eq!(
        got,
        [
            "docs/a.md:4: (b.md#part-three): docs/b.md has no heading or <a id> with anchor #part-three",
            "docs/a.md:4: (c.md): docs/c.md does not exist",
            "docs/a.md:5: (../../x.md): points outside the repository",
        ]
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
