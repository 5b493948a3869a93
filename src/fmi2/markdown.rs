//! The Markdown of `docs/` as HTML for the documentation page inside an archive: headings,
//! paragraphs, lists, tables, fenced code, inline code, bold and italics, links (their text,
//! or a link when absolute) and raw HTML lines. Enough for the project's own pages; anything
//! else passes through as text.

/// `markdown` as an HTML fragment.
pub fn to_html(markdown: &str) -> String {
    let mut out = String::new();
    let lines: Vec<&str> = markdown.lines().collect();
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        let trimmed = line.trim_start();
        if trimmed.is_empty() {
            i += 1;
        } else if trimmed.starts_with("```") {
            out += "<pre>";
            i += 1;
            while i < lines.len() && !lines[i].trim_start().starts_with("```") {
                out += &escape(lines[i]);
                out += "\n";
                i += 1;
            }
            out += "</pre>\n";
            i += 1;
        } else if let Some((level, text)) = heading(line) {
            out += &format!("<h{level}>{}</h{level}>\n", inline(text));
            i += 1;
        } else if trimmed.starts_with('<') {
            out += line;
            out += "\n";
            i += 1;
        } else if trimmed.starts_with('|') {
            let start = i;
            while i < lines.len() && lines[i].trim_start().starts_with('|') {
                i += 1;
            }
            out += &table(&lines[start..i]);
        } else if trimmed.starts_with("- ") {
            out += "<ul>\n";
            while i < lines.len() && lines[i].trim_start().starts_with("- ") {
                let mut item = lines[i].trim_start()[2..].to_string();
                i += 1;
                while i < lines.len() && lines[i].starts_with("  ") && !lines[i].trim().is_empty() {
                    item += " ";
                    item += lines[i].trim();
                    i += 1;
                }
                out += &format!("<li>{}</li>\n", inline(&item));
            }
            out += "</ul>\n";
        } else {
            let mut text = String::new();
            while i < lines.len() && continues_paragraph(lines[i]) {
                if !text.is_empty() {
                    text += " ";
                }
                text += lines[i].trim();
                i += 1;
            }
            out += &format!("<p>{}</p>\n", inline(&text));
        }
    }
    out
}

fn continues_paragraph(line: &str) -> bool {
    let t = line.trim_start();
    !(t.is_empty()
        || t.starts_with("```")
        || t.starts_with('|')
        || t.starts_with("- ")
        || t.starts_with('<')
        || heading(line).is_some())
}

fn heading(line: &str) -> Option<(usize, &str)> {
    let level = line.chars().take_while(|&c| c == '#').count();
    if (1..=6).contains(&level) {
        line[level..].strip_prefix(' ').map(|t| (level, t))
    } else {
        None
    }
}

fn table(rows: &[&str]) -> String {
    let cells = |row: &str| -> Vec<String> {
        let row = row.trim().trim_start_matches('|').trim_end_matches('|');
        split_cells(row)
            .into_iter()
            .map(|c| inline(c.trim()))
            .collect()
    };
    let mut out = String::from("<table>\n");
    for (k, row) in rows.iter().enumerate() {
        if k == 1 && row.chars().all(|c| matches!(c, '|' | '-' | ':' | ' ')) {
            continue;
        }
        let tag = if k == 0 { "th" } else { "td" };
        out += "<tr>";
        for c in cells(row) {
            out += &format!("<{tag}>{c}</{tag}>");
        }
        out += "</tr>\n";
    }
    out + "</table>\n"
}

/// Cells split at `|` outside code spans, with `\|` as a literal bar.
fn split_cells(row: &str) -> Vec<String> {
    let mut cells = vec![String::new()];
    let mut code = false;
    let mut chars = row.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' if chars.peek() == Some(&'|') => {
                cells.last_mut().expect("one cell").push('|');
                chars.next();
            }
            '`' => {
                code = !code;
                cells.last_mut().expect("one cell").push(c);
            }
            '|' if !code => cells.push(String::new()),
            _ => cells.last_mut().expect("one cell").push(c),
        }
    }
    cells
}

/// HTML-escaped text.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Inline markup of one block's text.
fn inline(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(c) = rest.chars().next() {
        if c == '`' {
            if let Some(end) = rest[1..].find('`') {
                out += &format!("<code>{}</code>", escape(&rest[1..1 + end]));
                rest = &rest[end + 2..];
                continue;
            }
        }
        if let Some(body) = rest.strip_prefix("**") {
            if let Some(end) = body.find("**") {
                out += &format!("<b>{}</b>", inline(&body[..end]));
                rest = &body[end + 2..];
                continue;
            }
        }
        if c == '[' {
            if let Some((label, url, len)) = link(rest) {
                if url.starts_with("http://") || url.starts_with("https://") {
                    out += &format!("<a href=\"{}\">{}</a>", escape(url), inline(label));
                } else {
                    out += &inline(label);
                }
                rest = &rest[len..];
                continue;
            }
        }
        out += &escape(&rest[..c.len_utf8()]);
        rest = &rest[c.len_utf8()..];
    }
    out
}

/// `[label](url)` at the start of `s`: the label, the url and the length taken.
fn link(s: &str) -> Option<(&str, &str, usize)> {
    let close = s.find("](")?;
    let end = s[close + 2..].find(')')? + close + 2;
    Some((&s[1..close], &s[close + 2..end], end + 1))
}

#[cfg(test)]
mod tests {
    use super::to_html;

    #[test]
    fn blocks_and_inline_markup() {
        let md = "# Title\n\nA *plain* paragraph\nwith `a < b` and **bold**.\n\n- one\n  more\n- [two](model.md#x)\n\n| a | b |\n|---|---|\n| `x\\|y` | [w](https://e.org) |\n\n<a id=\"k\"></a>\n```\nfn f() {}\n```\n";
        assert_eq!(
            to_html(md),
            "<h1>Title</h1>\n<p>A *plain* paragraph with <code>a &lt; b</code> and <b>bold</b>.</p>\n\
             <ul>\n<li>one more</li>\n<li>two</li>\n</ul>\n<table>\n<tr><th>a</th><th>b</th></tr>\n\
             <tr><td><code>x|y</code></td><td><a href=\"https://e.org\">w</a></td></tr>\n</table>\n\
             <a id=\"k\"></a>\n<pre>fn f() {}\n</pre>\n"
        );
    }
}
