//! HTML documentation of an FMU (`documentation/index.html`) from its Markdown text, and
//! the variable table as Markdown or HTML.

use crate::variables::{Causality, Variable};
use std::borrow::Cow;

/// Marker line before the generated variable table of a Markdown documentation.
pub const BEGIN_VARIABLES: &str =
    "<!-- BEGIN VARIABLES (generated: cargo run -p fmu_build -- --write-golden) -->";
/// See [`BEGIN_VARIABLES`].
pub const END_VARIABLES: &str = "<!-- END VARIABLES -->";

/// Escape text for HTML (quick-xml's escaping: `<`, `>`, `&`, `'`, `"`).
pub fn escape(s: &str) -> Cow<'_, str> {
    quick_xml::escape::escape(s)
}

fn display<A>(v: &Variable<A>, x: Option<f64>) -> String {
    x.map(|x| v.ty.value_text(x)).unwrap_or_default()
}

fn type_name<A>(v: &Variable<A>) -> &'static str {
    v.ty.type_name()
}

fn unit_text<A>(v: &Variable<A>) -> String {
    match (v.unit, v.display_unit) {
        (Some(u), Some(d)) => format!("{u} ({d})"),
        (Some(u), None) => u.to_string(),
        _ => String::new(),
    }
}

/// A variable table as Markdown (the generated section of a model's documentation).
pub fn variables_markdown<A>(vars: &[Variable<A>]) -> String {
    let mut s = String::from(
        "| # | name | vr | type | causality | variability | unit (display) | start | min | max | description |\n\
         |---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for v in vars {
        s.push_str(&format!(
            "| {} | `{}` | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            v.index(),
            v.name,
            v.value_reference,
            type_name(v),
            v.causality.xml_name(),
            v.variability.xml_name(),
            unit_text(v),
            display(v, v.start),
            display(v, v.min),
            display(v, v.max),
            v.description.replace('|', "\\|"),
        ));
    }
    s
}

/// `text` (Markdown documentation) with its generated variable section (between
/// [`BEGIN_VARIABLES`] and [`END_VARIABLES`]) replaced by the table `vars`. `None` when the
/// markers are missing.
pub fn with_current_variables<A>(text: &str, vars: &[Variable<A>]) -> Option<String> {
    let a = text.find(BEGIN_VARIABLES)? + BEGIN_VARIABLES.len();
    let b = text[a..].find(END_VARIABLES)? + a;
    Some(format!(
        "{}\n\n{}\n{}",
        &text[..a],
        variables_markdown(vars),
        &text[b..]
    ))
}

fn inline(s: &str) -> String {
    // Escape, then `code`, [text](link) and **bold**.
    let mut out = String::new();
    let mut rest = s;
    while let Some(i) = rest.find('`') {
        out.push_str(&inline_plain(&rest[..i]));
        let after = &rest[i + 1..];
        match after.find('`') {
            Some(j) => {
                out.push_str(&format!("<code>{}</code>", escape(&after[..j])));
                rest = &after[j + 1..];
            }
            None => {
                out.push_str(&inline_plain(&rest[i..]));
                rest = "";
            }
        }
    }
    out.push_str(&inline_plain(rest));
    // **bold**, also around code spans.
    while out.matches("**").count() >= 2 {
        let a = out.find("**").expect("counted");
        let b = out[a + 2..].find("**").expect("counted") + a + 2;
        out = format!(
            "{}<strong>{}</strong>{}",
            &out[..a],
            &out[a + 2..b],
            &out[b + 2..]
        );
    }
    out
}

fn inline_plain(s: &str) -> String {
    let e = escape(s);
    // [text](url)
    let mut out = String::new();
    let mut rest = e.as_ref();
    while let Some(a) = rest.find('[') {
        let Some(m) = rest[a..].find("](").map(|m| m + a) else {
            break;
        };
        let Some(c) = rest[m..].find(')').map(|c| c + m) else {
            break;
        };
        out.push_str(&rest[..a]);
        out.push_str(&format!(
            "<a href=\"{}\">{}</a>",
            &rest[m + 2..c],
            &rest[a + 1..m]
        ));
        rest = &rest[c + 1..];
    }
    out.push_str(rest);
    out
}

fn variables_html<A>(vars: &[Variable<A>]) -> String {
    let mut s = String::from(
        "<table>\n<tr><th>#</th><th>name</th><th>vr</th><th>type</th><th>causality</th>\
         <th>variability</th><th>unit (display)</th><th>start</th><th>min</th><th>max</th>\
         <th>description</th></tr>\n",
    );
    for v in vars {
        let class = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Independent => "independent",
            Causality::Local => "local",
        };
        s.push_str(&format!(
            "<tr class=\"{class}\"><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.index(),
            escape(&v.name),
            v.value_reference,
            type_name(v),
            v.causality.xml_name(),
            v.variability.xml_name(),
            escape(&unit_text(v)),
            display(v, v.start),
            display(v, v.min),
            display(v, v.max),
            escape(&v.description),
        ));
    }
    s.push_str("</table>\n");
    s
}

/// `documentation/index.html`: the Markdown documentation `md` rendered to HTML (headings,
/// paragraphs, lists, tables, code blocks, `code`, **bold**, links), its generated variable
/// section replaced by an HTML table of `vars`.
pub fn documentation_html<A>(md: &str, title: &str, vars: &[Variable<A>]) -> String {
    let mut body = String::new();
    let mut lines = md.lines().peekable();
    let mut para: Vec<String> = Vec::new();
    let flush = |para: &mut Vec<String>, body: &mut String| {
        if !para.is_empty() {
            body.push_str(&format!("<p>{}</p>\n", inline(&para.join(" "))));
            para.clear();
        }
    };
    while let Some(line) = lines.next() {
        let t = line.trim_end();
        if t.starts_with(BEGIN_VARIABLES) {
            flush(&mut para, &mut body);
            body.push_str(&variables_html(vars));
            for l in lines.by_ref() {
                if l.starts_with(END_VARIABLES) {
                    break;
                }
            }
        } else if t.starts_with("```") {
            flush(&mut para, &mut body);
            body.push_str("<pre><code>");
            for l in lines.by_ref() {
                if l.trim_end().starts_with("```") {
                    break;
                }
                body.push_str(&escape(l));
                body.push('\n');
            }
            body.push_str("</code></pre>\n");
        } else if let Some(h) = t.strip_prefix('#') {
            flush(&mut para, &mut body);
            let level = 1 + h.chars().take_while(|c| *c == '#').count();
            let title = h.trim_start_matches('#').trim();
            body.push_str(&format!("<h{level}>{}</h{level}>\n", inline(title)));
        } else if t.starts_with("* ") || t.starts_with("- ") {
            flush(&mut para, &mut body);
            body.push_str("<ul>\n");
            let mut item = t[2..].to_string();
            loop {
                match lines.peek() {
                    Some(n) if n.starts_with("  ") && !n.trim().is_empty() => {
                        item.push(' ');
                        item.push_str(n.trim());
                        lines.next();
                    }
                    Some(n) if n.starts_with("* ") || n.starts_with("- ") => {
                        body.push_str(&format!("<li>{}</li>\n", inline(&item)));
                        item = n[2..].to_string();
                        lines.next();
                    }
                    _ => break,
                }
            }
            body.push_str(&format!("<li>{}</li>\n</ul>\n", inline(&item)));
        } else if t.starts_with('|') {
            flush(&mut para, &mut body);
            body.push_str("<table>\n");
            let mut rows = vec![t.to_string()];
            while let Some(n) = lines.peek() {
                if !n.starts_with('|') {
                    break;
                }
                rows.push(n.trim_end().to_string());
                lines.next();
            }
            for (k, r) in rows.iter().enumerate() {
                if k == 1 && r.contains("---") {
                    continue;
                }
                let tag = if k == 0 { "th" } else { "td" };
                let cells: Vec<String> = r
                    .trim_matches('|')
                    .split(" | ")
                    .map(|c| format!("<{tag}>{}</{tag}>", inline(c.trim())))
                    .collect();
                body.push_str(&format!("<tr>{}</tr>\n", cells.join("")));
            }
            body.push_str("</table>\n");
        } else if t.trim().is_empty() || t.starts_with("<!--") {
            flush(&mut para, &mut body);
        } else {
            para.push(t.trim().to_string());
        }
    }
    flush(&mut para, &mut body);
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{title} FMU</title>\n<style>\n\
         body {{ font-family: sans-serif; max-width: 70em; margin: 2em auto; line-height: 1.4; }}\n\
         table {{ border-collapse: collapse; font-size: 0.85em; }}\n\
         td, th {{ border: 1px solid #ccc; padding: 0.2em 0.4em; vertical-align: top; }}\n\
         tr.parameter {{ background: #f4f8ff; }} tr.input {{ background: #f4fff4; }}\n\
         pre {{ background: #f6f6f6; padding: 0.8em; overflow-x: auto; }}\n\
         </style>\n</head>\n<body>\n{body}</body>\n</html>\n"
    )
}
