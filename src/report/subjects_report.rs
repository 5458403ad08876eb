//! One device, many patients, as a table: for each design (a study's damped optimum, a sweep's
//! job), for how many subjects of the set it stays stable, the worst ρ, the basin, the cycles
//! held, the worst-angle RMS and who it fails for (`pelvic_core::analysis::subjects`).

use pelvic_core::analysis::subjects::SubjectsSummary;

use super::document::Doc;

/// One design's row: its name, ability, support (fraction of the base body weight), check.
pub type Row<'a> = (String, f64, f64, &'a SubjectsSummary);

/// The table's header; the first column is `first` (`design`, `job`).
fn header(first: &str) -> [&str; 9] {
    [
        first,
        "ability",
        "support (% BW)",
        "stable on",
        "worst ρ",
        "fewest perturbed starts back",
        "fewest cycles held",
        "worst-angle RMS of the last cycle (°)",
        "not stable for",
    ]
}

/// One row's cells (words where a number is missing, never NaN).
fn cells(name: &str, ability: f64, support_bw: f64, s: &SubjectsSummary) -> Vec<String> {
    let no_gait = s
        .rows
        .iter()
        .filter(|r| r.spectral_radius.is_none())
        .count();
    let fails: Vec<&str> = s
        .rows
        .iter()
        .filter(|r| !r.stable)
        .map(|r| r.subject.strip_prefix("fukuchi_").unwrap_or(&r.subject))
        .collect();
    let fewest = |f: &dyn Fn(&pelvic_core::analysis::subjects::SubjectRow) -> (usize, usize)| {
        s.rows
            .iter()
            .map(f)
            .min_by_key(|v| v.0)
            .map_or("–".to_string(), |(a, b)| format!("{a}/{b}"))
    };
    vec![
        name.to_string(),
        format!("{:.0} %", 100.0 * ability),
        format!("{:.1}", 100.0 * support_bw),
        format!("{} of {}", s.stable_count, s.rows.len()),
        match s.worst_rho {
            Some(r) => format!("{r:.3}"),
            None => format!("no periodic gait found for {no_gait}"),
        },
        fewest(&|r| (r.returned, r.starts)),
        fewest(&|r| (r.cycles_completed, r.cycles)),
        s.worst_rms_deg
            .map_or("no cycle held by one".to_string(), |v| format!("{v:.2}")),
        if fails.is_empty() {
            "—".into()
        } else {
            fails.join(", ")
        },
    ]
}

/// The table of `rows` under the first column `first`.
pub fn table(d: &mut Doc, first: &str, rows: &[Row]) {
    d.table(
        &header(first),
        rows.iter()
            .map(|(n, a, bw, s)| cells(n, *a, *bw, s))
            .collect(),
    );
}

/// What "stable" means in these tables.
pub const STABLE_MEANS: &str = "\"Stable\" on a subject: on that subject's own gait reference, mass, height, speed and stride time, with the support at the design's % of that subject's body weight, a periodic gait with ρ < 1, every perturbed start (±2°, ±10°/s) back within 0.1° after 20 cycles, and every cycle of the 100 from the reference start held (docs/MODEL.md §9.3). The RMS is that of the last of those cycles against the subject's own reference, the worst angle of ψ, θ, φ and the worst subject.";

/// The study's section: each damped stable optimum on each subject (`subjects.json`).
pub fn study_section(d: &mut Doc, s: &crate::results::StudySubjects) {
    d.h(
        2,
        "One device, many patients: each damped optimum on each subject",
    );
    let all = s
        .designs
        .iter()
        .filter(|x| x.check.stable_count == x.check.rows.len())
        .count();
    d.p(&format!(
        "Each damped stable optimum of the study, designed for the mean gait, checked unchanged on each of the {} subjects of the set `{}`: stable on every subject for {all} of {} optima. {STABLE_MEANS}",
        s.designs.first().map_or(0, |x| x.check.rows.len()),
        s.set,
        s.designs.len()
    ));
    let rows: Vec<Row> = s
        .designs
        .iter()
        .map(|x| (x.name.clone(), x.ability, x.support_fraction_bw, &x.check))
        .collect();
    table(d, "design", &rows);
}
