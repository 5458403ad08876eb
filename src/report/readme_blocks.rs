//! The README's generated blocks: the numbers of the committed study snapshot (`docs/study`)
//! as the README quotes them, made from its `study.json` by the same code as the report's tables
//! (`pelvic-assist report --study docs/study --readme README.md` rewrites them; a test checks
//! that the README's blocks are what the snapshot gives), so no number there goes stale.
//!
//! A block sits between `<!-- generated: NAME … -->` and `<!-- end generated: NAME -->` lines;
//! everything outside the markers is left as written.

use super::document::Doc;
use super::lasting_report::{targets_header, targets_table};
use super::study_report::{evaluations_per_second, jobs_by_objective};
use crate::results::{PaperCase, StudyResult};
use pelvic_core::optimize::job::OptimizeResult;

/// The names of the blocks, in the order [`blocks`] gives them.
pub const BLOCK_NAMES: [&str; 3] = ["study-cases", "study-damped", "study-times"];

/// A case for people: `ability 60 %, support fixed 30 %`.
fn case_words(c: &PaperCase) -> String {
    match c.support_fixed_bw {
        Some(f) => format!(
            "ability {:.0} %, support fixed {:.0} %",
            100.0 * c.ability,
            100.0 * f
        ),
        None => format!("ability {:.0} %, support free", 100.0 * c.ability),
    }
}

/// An angle (deg) to two significant digits, at most two decimals: `0.68°`, `11°`.
fn deg2(v: f64) -> String {
    if !v.is_finite() {
        "–".into()
    } else if v.abs() >= 10.0 {
        format!("{v:.0}°")
    } else if v.abs() >= 1.0 {
        format!("{v:.1}°")
    } else {
        format!("{v:.2}°")
    }
}

/// Three RMS errors (deg) to two decimals, as the paper prints them: `0.68° 0.40° 0.34°`.
fn rms2(v: [f64; 3]) -> String {
    v.map(|x| format!("{x:.2}°")).join(" ")
}

/// `RMS ψ θ φ · cycles ok · last-cycle RMS ψ θ φ` of an optimum (one cycle from the reference
/// start; the cycles of its stability run).
fn cell(r: &OptimizeResult) -> String {
    let st = &r.stability;
    let three = |v: [f64; 3]| v.map(deg2).join(" ");
    let last = st.rms_deg_per_cycle.last().copied();
    format!(
        "{} · {}/{} · {}",
        rms2(r.one_cycle.rms_deg),
        st.cycles_completed,
        st.cycles,
        last.map_or("–".into(), three)
    )
}

/// A Markdown table alone (no heading), rendered as the report renders its tables.
fn table(header: &[&str], rows: Vec<Vec<String>>) -> String {
    let mut d = Doc::new("");
    d.table(header, rows);
    d.markdown().trim_end().to_string()
}

/// `lo–hi` of wall times (s), `–` for none.
fn span_s(v: &[f64]) -> String {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if v.is_empty() {
        "–".into()
    } else if format!("{lo:.0}") == format!("{hi:.0}") {
        format!("{lo:.0} s")
    } else {
        format!("{lo:.0}–{hi:.0} s")
    }
}

/// Evaluations per second of a set of jobs, for people.
fn rate(jobs: &[&OptimizeResult]) -> String {
    evaluations_per_second(jobs).map_or("–".into(), |v| format!("{v:.0} evaluations/s"))
}

/// The blocks of the study `r` whose body weight is `bw_n` (N), named as [`BLOCK_NAMES`].
pub fn blocks(r: &StudyResult, bw_n: f64) -> Vec<(&'static str, String)> {
    // The paper's and the periodic optima, per case.
    let mut rows: Vec<Vec<String>> = r
        .cases
        .iter()
        .map(|(c, res)| {
            let periodic = r
                .periodic_cases
                .iter()
                .find(|(p, _)| p.name == c.name)
                .map_or("—".into(), |(_, p)| cell(p));
            let support = format!(
                "{:.0} % BW{}",
                100.0 * res.support_fraction_bw,
                c.paper_support_bw
                    .map(|p| format!(" ({:.0} %)", 100.0 * p))
                    .unwrap_or_default()
            );
            vec![case_words(c), support, cell(res), periodic]
        })
        .collect();
    if let Some(t2) = &r.table2 {
        let st = &t2.stability;
        rows.push(vec![
            "the paper's Table 2 design, ability 0 %".into(),
            format!(
                "{:.0} % BW",
                100.0 * pelvic_core::model::Design::table2().f_g_n / bw_n
            ),
            format!(
                "{} · {}/{}",
                rms2(t2.one_cycle.rms_deg),
                st.cycles_completed,
                st.cycles
            ),
            "—".into(),
        ]);
    }
    let periodic_cycles = r.options.periodic_cycles;
    let cases = table(
        &[
            "case",
            "support found (paper's)",
            "paper's objective (1 cycle): RMS ψ θ φ · cycles ok · last cycle's RMS",
            &format!("periodic objective ({periodic_cycles} cycles): RMS ψ θ φ · cycles ok · last cycle's RMS"),
        ],
        rows,
    );
    // The damped stable optima over their seeds: the report's targets table.
    let mut names: Vec<&str> = r.lasting.iter().map(|l| l.case.as_str()).collect();
    names.dedup();
    let seeds = r.lasting.iter().map(|l| l.replicate + 1).max().unwrap_or(1);
    let (body, met) = targets_table(&r.lasting, &names, r.options.rho_max);
    let n = body.len();
    let damped = format!(
        "{}\n\n{met} of {n} cases meet every target at every seed (ρ ≤ {}, every perturbed start back, every cycle of 100, each angle within 2×).",
        table(&targets_header(seeds), body),
        r.options.rho_max
    );
    // What each part cost.
    let [(_, paper), (_, periodic), (_, undamped), (_, damped_jobs)] = jobs_by_objective(r);
    let walls = |v: &[&OptimizeResult]| v.iter().map(|x| x.wall_time_s).collect::<Vec<_>>();
    let sum = |v: &[&OptimizeResult]| v.iter().map(|x| x.wall_time_s).sum::<f64>();
    let evals = |v: &[&OptimizeResult]| v.first().map_or(0, |x| x.job.cmaes.max_evals);
    let threads = r.cases.first().map_or(0, |(_, x)| x.threads);
    let mut times = format!(
        "The study took {:.0} s ({:.1} min) on {threads} threads: the paper's {} cases {} each at {} evaluations ({:.0} s, {}), ",
        r.wall_time_s,
        r.wall_time_s / 60.0,
        paper.len(),
        span_s(&walls(&paper)),
        evals(&paper),
        sum(&paper),
        rate(&paper),
    );
    if !periodic.is_empty() {
        times.push_str(&format!(
            "the periodic ones {} ({:.0} s, {}), ",
            span_s(&walls(&periodic)),
            sum(&periodic),
            rate(&periodic)
        ));
    }
    times.push_str(&format!(
        "the {} undamped stable jobs of {} evaluations {} ({:.0} s, {}), the {} damped ones {} ({:.0} s, {}); the robustness checks, the Table 2 run and the sensitivity analysis the remaining {:.0} s. The support found is {:.0}–{:.0} % of the body weight ({bw_n:.0} N).",
        undamped.len(),
        evals(&undamped),
        span_s(&walls(&undamped)),
        sum(&undamped),
        rate(&undamped),
        damped_jobs.len(),
        span_s(&walls(&damped_jobs)),
        sum(&damped_jobs),
        rate(&damped_jobs),
        (r.wall_time_s - sum(&paper) - sum(&periodic) - sum(&undamped) - sum(&damped_jobs)).max(0.0),
        paper.iter().map(|x| 100.0 * x.support_fraction_bw).fold(f64::INFINITY, f64::min),
        paper.iter().map(|x| 100.0 * x.support_fraction_bw).fold(f64::NEG_INFINITY, f64::max),
    ));
    vec![
        (BLOCK_NAMES[0], cases),
        (BLOCK_NAMES[1], damped),
        (BLOCK_NAMES[2], times),
    ]
}

/// Why a text's blocks could not be replaced.
#[derive(Debug, PartialEq, thiserror::Error)]
pub enum BlockError {
    /// A block's begin or end marker is missing, or they are out of order.
    #[error("no block `{0}`: expected a line starting `<!-- generated: {0}` and, after it, a line `<!-- end generated: {0} -->`")]
    Missing(String),
}

/// The begin marker's prefix and the end marker of block `name`.
fn markers(name: &str) -> (String, String) {
    (
        format!("<!-- generated: {name}"),
        format!("<!-- end generated: {name} -->"),
    )
}

/// Where the body of block `name` lies in `text`: from the line after its begin marker to
/// the start of its end marker's line.
fn block_span(text: &str, name: &str) -> Result<(usize, usize), BlockError> {
    let (begin, end) = markers(name);
    let missing = || BlockError::Missing(name.to_string());
    let b = text.find(&begin).ok_or_else(missing)?;
    let body_start = b + text[b..].find('\n').ok_or_else(missing)? + 1;
    let e = body_start + text[body_start..].find(&end).ok_or_else(missing)?;
    Ok((body_start, e))
}

/// The body of block `name` in `text` (between its marker lines, without them or the last
/// line break), or why not.
pub fn block_body<'a>(text: &'a str, name: &str) -> Result<&'a str, BlockError> {
    let (start, end) = block_span(text, name)?;
    Ok(text[start..end].trim_end_matches('\n'))
}

/// `text` with the body of each block of `blocks` replaced; every other line as it was. Nothing
/// is replaced unless every block is found.
pub fn replace_blocks(text: &str, blocks: &[(&str, String)]) -> Result<String, BlockError> {
    let mut out = text.to_string();
    for (name, body) in blocks {
        let (start, end) = block_span(&out, name)?;
        out = format!("{}{}\n{}", &out[..start], body.trim_end(), &out[end..]);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_are_replaced_and_nothing_else() {
        let text =
            "a\n<!-- generated: x (made by y) -->\nold\nlines\n<!-- end generated: x -->\nb\n";
        let out = replace_blocks(text, &[("x", "new".into())]).unwrap();
        assert_eq!(
            out,
            "a\n<!-- generated: x (made by y) -->\nnew\n<!-- end generated: x -->\nb\n"
        );
        assert_eq!(block_body(&out, "x").unwrap(), "new");
        // Idempotent.
        assert_eq!(replace_blocks(&out, &[("x", "new".into())]).unwrap(), out);
    }

    #[test]
    fn a_missing_marker_is_an_error_naming_the_block() {
        let empty = "<!-- generated: x -->\n<!-- end generated: x -->\n";
        assert_eq!(
            replace_blocks(empty, &[("x", "new".into())]).unwrap(),
            "<!-- generated: x -->\nnew\n<!-- end generated: x -->\n"
        );
        let text = "<!-- generated: x -->\nold\n";
        let e = replace_blocks(text, &[("x", "new".into())]).unwrap_err();
        assert_eq!(e, BlockError::Missing("x".into()));
        assert!(e.to_string().contains("<!-- end generated: x -->"));
        assert!(replace_blocks("plain", &[("y", String::new())]).is_err());
    }

    #[test]
    fn angles_keep_two_significant_digits() {
        assert_eq!(deg2(0.684), "0.68°");
        assert_eq!(deg2(7.71), "7.7°");
        assert_eq!(deg2(11.4), "11°");
        assert_eq!(deg2(f64::NAN), "–");
    }
}
