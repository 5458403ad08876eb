//! Packaging: the `.fmu` archive (binary, model description, documentation, resources), the
//! HTML documentation and the variable table of `docs/FMU.md`, all from the variable table.

use super::variables::{variables, Causality, VarType, Variable};
use super::xml::{escape, model_description_xml, real};
use super::MODEL_IDENTIFIER;
use pelvic_core::model::Design;
use std::io::{self, Write};
use std::path::Path;

/// The user documentation (`docs/FMU.md`), the source of `documentation/index.html`.
pub const FMU_MD: &str = include_str!("../../../docs/FMU.md");

/// Marker lines around the generated variable table in `docs/FMU.md`.
pub const BEGIN_VARIABLES: &str =
    "<!-- BEGIN VARIABLES (generated: cargo run --bin fmu_build -- --write-golden) -->";
/// See [`BEGIN_VARIABLES`].
pub const END_VARIABLES: &str = "<!-- END VARIABLES -->";

/// The FMI platform folder of this build (`binaries/<platform>`).
pub fn platform() -> &'static str {
    if cfg!(all(target_os = "linux", target_pointer_width = "64")) {
        "linux64"
    } else if cfg!(all(target_os = "linux", target_pointer_width = "32")) {
        "linux32"
    } else if cfg!(all(target_os = "windows", target_pointer_width = "64")) {
        "win64"
    } else if cfg!(all(target_os = "windows", target_pointer_width = "32")) {
        "win32"
    } else if cfg!(target_os = "macos") {
        "darwin64"
    } else {
        "unknown"
    }
}

/// File name of the binary inside the FMU (`PelvicAssist.so` on Linux).
pub fn binary_name() -> String {
    let ext = if cfg!(target_os = "windows") {
        "dll"
    } else if cfg!(target_os = "macos") {
        "dylib"
    } else {
        "so"
    };
    format!("{MODEL_IDENTIFIER}.{ext}")
}

/// The file name of the shared library cargo builds for this crate
/// (`libpelvic_fmu.so` on Linux).
pub fn cdylib_name() -> String {
    format!(
        "{}pelvic_fmu{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    )
}

fn display(v: &Variable, x: Option<f64>) -> String {
    match x {
        None => String::new(),
        Some(x) => match v.ty {
            VarType::Real => real(x),
            VarType::Boolean => if x != 0.0 { "true" } else { "false" }.into(),
            _ => format!("{}", x as i64),
        },
    }
}

fn type_name(v: &Variable) -> &'static str {
    match v.ty {
        VarType::Enumeration(e) => e.type_name(),
        t => t.xml_name(),
    }
}

fn unit_text(v: &Variable) -> String {
    match (v.unit, v.display_unit) {
        (Some(u), Some(d)) => format!("{u} ({d})"),
        (Some(u), None) => u.to_string(),
        _ => String::new(),
    }
}

/// The variable table as Markdown (the generated section of `docs/FMU.md`).
pub fn variables_markdown() -> String {
    let mut s = String::from(
        "| # | name | vr | type | causality | variability | unit (display) | start | min | max | description |\n\
         |---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for v in variables() {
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

/// `text` (the contents of `docs/FMU.md`) with its generated variable section replaced by
/// the current table. `None` when the markers are missing.
pub fn with_current_variables(text: &str) -> Option<String> {
    let a = text.find(BEGIN_VARIABLES)? + BEGIN_VARIABLES.len();
    let b = text[a..].find(END_VARIABLES)? + a;
    Some(format!(
        "{}\n\n{}\n{}",
        &text[..a],
        variables_markdown(),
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
    let mut rest = e.as_str();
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

fn variables_html() -> String {
    let mut s = String::from(
        "<table>\n<tr><th>#</th><th>name</th><th>vr</th><th>type</th><th>causality</th>\
         <th>variability</th><th>unit (display)</th><th>start</th><th>min</th><th>max</th>\
         <th>description</th></tr>\n",
    );
    for v in variables() {
        let class = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Independent => "independent",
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

/// `documentation/index.html`: `docs/FMU.md` rendered to HTML, with the variable table
/// generated from the variable table.
pub fn documentation_html() -> String {
    let mut body = String::new();
    let mut lines = FMU_MD.lines().peekable();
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
            body.push_str(&variables_html());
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
         <title>{MODEL_IDENTIFIER} FMU</title>\n<style>\n\
         body {{ font-family: sans-serif; max-width: 70em; margin: 2em auto; line-height: 1.4; }}\n\
         table {{ border-collapse: collapse; font-size: 0.85em; }}\n\
         td, th {{ border: 1px solid #ccc; padding: 0.2em 0.4em; vertical-align: top; }}\n\
         tr.parameter {{ background: #f4f8ff; }} tr.input {{ background: #f4fff4; }}\n\
         pre {{ background: #f6f6f6; padding: 0.8em; overflow-x: auto; }}\n\
         </style>\n</head>\n<body>\n{body}</body>\n</html>\n"
    )
}

/// Write the FMU archive to `out_path` from the shared library at `so_path`:
/// `modelDescription.xml`, `binaries/<platform>/PelvicAssist.<ext>`, `documentation/index.html`
/// and `resources/design_table2.json`, deflate-compressed, forward slashes, fixed timestamps
/// (the archive is reproducible). Written to a temporary file first and renamed.
pub fn build_fmu(out_path: &Path, so_path: &Path) -> io::Result<()> {
    use zip::write::SimpleFileOptions;
    let binary = std::fs::read(so_path).map_err(|e| {
        io::Error::new(
            e.kind(),
            format!("cannot read the FMU binary {}: {e}", so_path.display()),
        )
    })?;
    if let Some(dir) = out_path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let tmp = out_path.with_extension(format!("fmu.tmp{}", std::process::id()));
    let zerr = |e: zip::result::ZipError| io::Error::other(e.to_string());
    {
        let file = std::fs::File::create(&tmp)?;
        let mut zip = zip::ZipWriter::new(io::BufWriter::new(file));
        let opts =
            SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let entries: [(String, Vec<u8>, u32); 4] = [
            (
                "modelDescription.xml".into(),
                model_description_xml().into_bytes(),
                0o644,
            ),
            (
                format!("binaries/{}/{}", platform(), binary_name()),
                binary,
                0o755,
            ),
            (
                "documentation/index.html".into(),
                documentation_html().into_bytes(),
                0o644,
            ),
            (
                "resources/design_table2.json".into(),
                Design::table2().to_json().into_bytes(),
                0o644,
            ),
        ];
        for (name, data, mode) in entries {
            zip.start_file(name, opts.unix_permissions(mode))
                .map_err(zerr)?;
            zip.write_all(&data)?;
        }
        zip.finish().map_err(zerr)?.flush()?;
    }
    std::fs::rename(&tmp, out_path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn documentation_has_every_variable() {
        let html = documentation_html();
        for v in variables() {
            assert!(html.contains(&escape(&v.name)), "{}", v.name);
        }
        assert!(html.contains("<pre><code>"));
        assert!(html.contains("<strong><code>device.preset</code></strong>"));
        assert!(!html.contains("**"));
    }
}
