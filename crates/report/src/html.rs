//! Self-contained HTML: inline CSS, PNG figures as base64 data URIs, no scripts, no external
//! resources (it opens offline).

use crate::document::{Block, Report};
use crate::error::Error;
use crate::escape::html as esc;
use crate::table::{Cell, Table};
use base64::Engine;
use std::fmt::Write;

const CSS: &str = "body{font-family:'DejaVu Sans',Verdana,sans-serif;max-width:1200px;margin:2em auto;\
padding:0 1em;color:#222;line-height:1.45}h1{font-size:1.7em}h2{border-bottom:1px solid #ccc;\
padding-bottom:.2em;margin-top:2em}table{border-collapse:collapse;margin:1em 0;font-size:.9em}\
th,td{border:1px solid #bbb;padding:.25em .6em;text-align:left}th{background:#f0f0f0}\
td.num{text-align:right;font-variant-numeric:tabular-nums}td.notrun{color:#a33;font-style:italic}\
caption{caption-side:top;text-align:left;font-weight:bold;padding:.3em 0}\
.notes{font-size:.85em;color:#555;margin-top:-.6em}figure{margin:1.5em 0}\
figure img{max-width:100%;height:auto;border:1px solid #ddd}figcaption{font-size:.9em;color:#444}\
.notrun-block{border-left:4px solid #c44;background:#fbeeee;padding:.5em 1em;margin:1em 0}\
pre{background:#f6f6f6;padding:.8em;overflow-x:auto;font-size:.85em}\
nav ul{columns:2;font-size:.9em}";

impl Report {
    /// The self-contained HTML page (UTF-8; every text escaped; figures as embedded PNGs).
    ///
    /// ```
    /// use report::Report;
    /// # let provenance = report::Provenance::toposafe(
    /// #     &report::RunInfo::now("doc".into(), serde_json::Value::Null, String::new(), 1),
    /// #     vec![],
    /// # );
    /// let report = Report { title: "a < b".into(), summary: vec![], sections: vec![], provenance };
    /// let html = report.to_html().unwrap();
    /// assert!(html.contains("a &lt; b") && !html.contains("a < b"));
    /// ```
    pub fn to_html(&self) -> Result<String, Error> {
        render(self)
    }
}

fn render(report: &Report) -> Result<String, Error> {
    let mut h = String::with_capacity(1 << 20);
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{}</title>\n<style>{CSS}</style>\n</head>\n<body>\n<h1>{}</h1>\n",
        esc(&report.title),
        esc(&report.title)
    );
    for p in &report.summary {
        let _ = writeln!(h, "<p>{}</p>", esc(p));
    }
    h.push_str("<nav><ul>\n");
    for s in &report.sections {
        let _ = writeln!(
            h,
            "<li><a href=\"#{}\">{}</a></li>",
            esc(&s.id),
            esc(&s.title)
        );
    }
    h.push_str("<li><a href=\"#provenance\">Provenance</a></li>\n</ul></nav>\n");
    for s in &report.sections {
        let _ = writeln!(
            h,
            "<section id=\"{}\">\n<h2>{}</h2>",
            esc(&s.id),
            esc(&s.title)
        );
        for b in &s.blocks {
            block(&mut h, b);
        }
        h.push_str("</section>\n");
    }
    let _ = write!(
        h,
        "<section id=\"provenance\">\n<h2>Provenance</h2>\n<pre>{}</pre>\n</section>\n</body>\n</html>\n",
        esc(&report.provenance.to_json()?)
    );
    Ok(h)
}

fn block(h: &mut String, b: &Block) {
    match b {
        Block::Paragraph(p) => {
            let _ = writeln!(h, "<p>{}</p>", esc(p));
        }
        Block::Table(t) => table(h, t),
        Block::Figure(f) => {
            let data = base64::engine::general_purpose::STANDARD.encode(&f.png);
            let _ = writeln!(
                h,
                "<figure id=\"fig-{}\">\n<img src=\"data:image/png;base64,{data}\" width=\"{}\" \
                 height=\"{}\" alt=\"{}\">\n<figcaption><b>{}.</b> {} \
                 (files: figures/{}.png, figures/{}.svg)</figcaption>\n</figure>",
                esc(&f.id),
                f.width,
                f.height,
                esc(&f.title),
                esc(&f.title),
                esc(&f.caption),
                esc(&f.id),
                esc(&f.id)
            );
        }
        Block::Rules { title, rules } => {
            let _ = writeln!(h, "<p><b>{}</b></p>", esc(title));
            if rules.is_empty() {
                h.push_str("<p><i>(no rule)</i></p>\n");
            } else {
                h.push_str("<pre>");
                for r in rules {
                    let _ = writeln!(h, "{}", esc(r));
                }
                h.push_str("</pre>\n");
            }
        }
        Block::NotRun { what, reason } => {
            let _ = writeln!(
                h,
                "<div class=\"notrun-block\"><b>{}</b>: not run: {}</div>",
                esc(what),
                esc(reason)
            );
        }
    }
}

fn table(h: &mut String, t: &Table) {
    let _ = writeln!(
        h,
        "<table id=\"tab-{}\">\n<caption>{} <span style=\"font-weight:normal\">(tables/{}.csv)</span></caption>\n<thead><tr>",
        esc(&t.id),
        esc(&t.title),
        esc(&t.id)
    );
    for c in &t.columns {
        let _ = write!(h, "<th>{}</th>", esc(c));
    }
    h.push_str("</tr></thead>\n<tbody>\n");
    for row in &t.rows {
        h.push_str("<tr>");
        for c in row {
            let class = match c {
                Cell::Num { .. } | Cell::Int(_) => " class=\"num\"",
                Cell::NotRun(_) | Cell::NotRunRef { .. } => " class=\"notrun\"",
                _ => "",
            };
            let _ = write!(h, "<td{class}>{}</td>", esc(&c.display()));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</tbody>\n</table>\n");
    if !t.notes.is_empty() {
        h.push_str("<div class=\"notes\">");
        for n in &t.notes {
            let _ = write!(h, "<p>{}</p>", esc(n));
        }
        h.push_str("</div>\n");
    }
}
