//! Escaping for HTML text/attributes and Markdown table cells.

/// Escapes `&`, `<`, `>`, `"` and `'` for HTML text and attribute values.
pub(crate) fn html(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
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

/// Makes `s` safe inside a Markdown pipe-table cell (pipes escaped, newlines to spaces).
pub(crate) fn md_cell(s: &str) -> String {
    s.replace('|', "\\|").replace(['\n', '\r'], " ")
}

#[cfg(test)]
mod tests {
    // Expected strings written by hand from the HTML and CommonMark escaping rules.
    #[test]
    fn escapes_html_specials() {
        assert_eq!(
            super::html("a<b & \"c\" > 'd'"),
            "a&lt;b &amp; &quot;c&quot; &gt; &#39;d&#39;"
        );
    }

    #[test]
    fn escapes_markdown_pipes_and_newlines() {
        assert_eq!(super::md_cell("x | y\nz"), "x \\| y z");
    }
}
