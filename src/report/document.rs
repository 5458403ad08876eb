//! A generic report document: headings, paragraphs, tables and images, rendered to Markdown
//! and to a standalone HTML page from the same blocks.

use std::fmt::Write as _;

/// A report as blocks, rendered to Markdown and to HTML from the same content.
pub struct Doc {
    /// The HTML page's title.
    title: String,
    blocks: Vec<Block>,
}

/// One block of a [`Doc`].
enum Block {
    Heading(usize, String),
    Para(String),
    Table(Vec<String>, Vec<Vec<String>>),
    Image(String, String),
}

/// A table cell for Markdown: `|` escaped as `\|` (GitHub-flavoured Markdown ends a cell at a
/// bare pipe, even inside `|det DP|`) and a line break as a space.
fn md_cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// A table cell for HTML: escaped, and the spaces around ` / ` (the ψ / θ / φ triples) and
/// inside a number's unit made non-breaking, so a triple never wraps over three lines.
fn html_cell(s: &str) -> String {
    esc(s)
        .replace(" / ", "\u{a0}/\u{a0}")
        .replace(" °", "\u{a0}°")
}

/// `s` with the HTML special characters `&`, `<` and `>` escaped.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Doc {
    /// An empty document whose HTML page is titled `title`.
    pub fn new(title: &str) -> Doc {
        Doc {
            title: title.to_string(),
            blocks: Vec::new(),
        }
    }
    /// A heading of `level` (1 = the title).
    pub fn h(&mut self, level: usize, s: &str) {
        self.blocks.push(Block::Heading(level, s.into()));
    }
    /// A paragraph (`**` marks bold in the Markdown and is dropped in the HTML).
    pub fn p(&mut self, s: &str) {
        self.blocks.push(Block::Para(s.into()));
    }
    /// A table: a header row and the rows, cells as text.
    pub fn table(&mut self, header: &[&str], rows: Vec<Vec<String>>) {
        self.blocks.push(Block::Table(
            header.iter().map(|s| s.to_string()).collect(),
            rows,
        ));
    }
    /// An image `src` (a path relative to the document) with its caption `alt`.
    pub fn img(&mut self, alt: &str, src: &str) {
        self.blocks.push(Block::Image(alt.into(), src.into()));
    }
    /// Markdown text.
    pub fn markdown(&self) -> String {
        let mut s = String::new();
        for b in &self.blocks {
            match b {
                Block::Heading(l, t) => {
                    let _ = writeln!(s, "{} {t}\n", "#".repeat(*l));
                }
                Block::Para(t) => {
                    let _ = writeln!(s, "{t}\n");
                }
                Block::Table(h, rows) => {
                    let cells = |r: &[String]| r.iter().map(|c| md_cell(c)).collect::<Vec<_>>();
                    let _ = writeln!(s, "| {} |", cells(h).join(" | "));
                    let _ = writeln!(s, "|{}", "---|".repeat(h.len()));
                    for r in rows {
                        let _ = writeln!(s, "| {} |", cells(r).join(" | "));
                    }
                    s.push('\n');
                }
                Block::Image(alt, src) => {
                    let _ = writeln!(s, "![{alt}]({src})\n");
                }
            }
        }
        s
    }
    /// A standalone HTML page.
    pub fn html(&self) -> String {
        let mut s = format!(
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title>\n",
            esc(&self.title)
        );
        s.push_str("<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;line-height:1.4}table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#eee}img{max-width:100%}</style></head><body>\n");
        for b in &self.blocks {
            match b {
                Block::Heading(l, t) => {
                    let _ = writeln!(s, "<h{l}>{}</h{l}>", esc(t));
                }
                Block::Para(t) => {
                    let _ = writeln!(s, "<p>{}</p>", esc(t).replace("**", ""));
                }
                Block::Table(h, rows) => {
                    s.push_str("<table><tr>");
                    for c in h {
                        let _ = write!(s, "<th>{}</th>", esc(c));
                    }
                    s.push_str("</tr>\n");
                    for r in rows {
                        s.push_str("<tr>");
                        for c in r {
                            let _ = write!(s, "<td>{}</td>", html_cell(c));
                        }
                        s.push_str("</tr>\n");
                    }
                    s.push_str("</table>\n");
                }
                Block::Image(alt, src) => {
                    let _ = writeln!(
                        s,
                        "<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>",
                        esc(src),
                        esc(alt),
                        esc(alt)
                    );
                }
            }
        }
        s.push_str("</body></html>\n");
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markdown_and_html_render_the_same_blocks() {
        let mut d = Doc::new("t & u");
        d.h(2, "A <b>");
        d.p("**bold** text");
        d.table(&["x", "y"], vec![vec!["1".into(), "2".into()]]);
        d.img("cap", "f.png");
        assert_eq!(
            d.markdown(),
            "## A <b>\n\n**bold** text\n\n| x | y |\n|---|---|\n| 1 | 2 |\n\n![cap](f.png)\n\n"
        );
        let html = d.html();
        assert!(html.contains("<title>t &amp; u</title>"));
        assert!(html.contains("<h2>A &lt;b&gt;</h2>\n<p>bold text</p>\n"));
        assert!(html.contains("<tr><th>x</th><th>y</th></tr>\n<tr><td>1</td><td>2</td></tr>\n"));
        assert!(html.contains("<img src=\"f.png\" alt=\"cap\"><figcaption>cap</figcaption>"));
        assert!(html.ends_with("</body></html>\n"));
    }

    #[test]
    fn a_pipe_in_a_cell_is_escaped_and_a_triple_does_not_wrap() {
        let mut d = Doc::new("t");
        d.table(
            &["|det DP|^(1/6)", "RMS"],
            vec![vec!["|x|".into(), "0.68 / 0.40 / 0.34".into()]],
        );
        assert_eq!(
            d.markdown(),
            "| \\|det DP\\|^(1/6) | RMS |\n|---|---|\n| \\|x\\| | 0.68 / 0.40 / 0.34 |\n\n"
        );
        assert!(d
            .html()
            .contains("<td>0.68\u{a0}/\u{a0}0.40\u{a0}/\u{a0}0.34</td>"));
    }
}
