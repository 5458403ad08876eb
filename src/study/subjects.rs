//! The study's last phase, "one device, many patients": each damped stable optimum (every
//! seed) checked on each subject of a set (`pelvic_core::analysis::subjects`, without the
//! tolerance share), written to `subjects.json` beside `study.json` (whole or not at all) and
//! rendered by the report. [`add_to_study`] does the same for a finished study folder
//! (`stability --subjects fukuchi --study DIR`), then rewrites its report; or for a snapshot of
//! design files without `study.json`, writing the table alone (`subjects.md`).

use std::path::Path;

use pelvic_core::analysis::subjects;
use pelvic_core::case::Case;
use pelvic_core::model::Design;
use pelvic_core::optimize::job::OptimizeResult;
use pelvic_core::optimize::problem::ObjectiveKind;
use pelvic_core::subjects::SubjectSet;

use crate::error::{Error, Result};
use crate::files::{read_text, result_json, write_text};
use crate::report::document::Doc;
use crate::results::{
    paper_cases, DesignSubjects, PaperCase, StudyResult, StudySubjects, SUBJECTS_FILE,
};

/// The table alone, beside `subjects.json`.
pub const SUBJECTS_MARKDOWN: &str = "subjects.md";

/// The damped stable optima of a study's stable cases, in its order.
pub fn damped_optima(
    stable_cases: &[(PaperCase, OptimizeResult)],
) -> Vec<&(PaperCase, OptimizeResult)> {
    stable_cases
        .iter()
        .filter(|(_, r)| r.job.dampers && r.job.objective.kind == ObjectiveKind::Stable)
        .collect()
}

/// Check each damped stable optimum of `stable_cases` on each subject of `set` over the study
/// case `case`; `log` receives one line per optimum.
pub fn check(
    set: SubjectSet,
    case: &Case,
    stable_cases: &[(PaperCase, OptimizeResult)],
    log: &mut dyn FnMut(&str),
) -> Result<StudySubjects> {
    let optima: Vec<(String, f64, Design)> = damped_optima(stable_cases)
        .into_iter()
        .map(|(pc, r)| (r.job.name.clone(), pc.ability, r.design.clone()))
        .collect();
    check_designs(set, case, &optima, log)
}

/// Check each named design (name, ability, design) on each subject of `set` over `case`.
fn check_designs(
    set: SubjectSet,
    case: &Case,
    optima: &[(String, f64, Design)],
    log: &mut dyn FnMut(&str),
) -> Result<StudySubjects> {
    let spec = subjects::light_spec();
    let mut designs = Vec::new();
    for (name, ability, design) in optima {
        let report = subjects::check(set, case, design, *ability, &spec, &mut |_| {})?;
        log(&format!(
            "{name} on the {set} subjects: stable for {} of {}",
            report.stable_count,
            report.subjects.len()
        ));
        designs.push(DesignSubjects {
            name: name.clone(),
            ability: *ability,
            support_fraction_bw: report.support_fraction_bw,
            check: report.summary(set),
        });
    }
    Ok(StudySubjects { set, designs })
}

/// The damped stable optima of a study folder without `study.json` (a snapshot such as
/// docs/study keeps the design files only): `<case>_stable_dampers[_seed<n>].design.json` of
/// each paper case, in the paper's order, each at its case's ability.
fn design_files(dir: &Path) -> Result<Vec<(String, f64, Design)>> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map_err(Error::io(dir))?
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter_map(|f| f.strip_suffix(".design.json").map(str::to_string))
        .collect();
    names.sort();
    let mut out = Vec::new();
    for pc in paper_cases() {
        let stem = format!("{}_stable_dampers", pc.name);
        for n in names.iter().filter(|n| {
            n.strip_prefix(&stem)
                .is_some_and(|rest| rest.is_empty() || rest.starts_with("_seed"))
        }) {
            let path = dir.join(format!("{n}.design.json"));
            let design = Design::load(&path.to_string_lossy())?;
            out.push((n.clone(), pc.ability, design));
        }
    }
    Ok(out)
}

/// Write `subjects.json` into the study folder `dir`.
pub fn write(dir: &Path, s: &StudySubjects) -> Result<()> {
    let path = dir.join(SUBJECTS_FILE);
    write_text(&path, &result_json(&path, s)?)
}

/// `dir/subjects.json` if the folder has one (strict: an object, no key twice, none unknown).
pub fn read(dir: &Path) -> Result<Option<StudySubjects>> {
    let path = dir.join(SUBJECTS_FILE);
    if !path.exists() {
        return Ok(None);
    }
    pelvic_core::json::from_str_strict(&read_text(&path)?)
        .map(Some)
        .map_err(Error::strict_json(&path))
}

/// `subjects.md`: the table alone (for a folder whose report cannot be rewritten).
fn write_markdown(dir: &Path, s: &StudySubjects) -> Result<()> {
    let mut d = Doc::new("one device, many patients");
    d.h(
        1,
        "pelvic-assist: the study's damped optima on each subject",
    );
    crate::report::subjects_report::study_section(&mut d, s);
    write_text(&dir.join(SUBJECTS_MARKDOWN), &d.markdown())
}

/// Check the damped stable optima of the finished study in `dir` on `set` and write
/// `dir/subjects.json` and `dir/subjects.md` (the table alone); with `dir/study.json` also the
/// report again (`report --study`), without it (a snapshot of design files) the optima are
/// the `<case>_stable_dampers*.design.json` files on the default case. Returns what was
/// written and whether the report was rewritten.
pub fn add_to_study(
    dir: &Path,
    set: SubjectSet,
    log: &mut dyn FnMut(&str),
) -> Result<(StudySubjects, bool)> {
    let path = dir.join("study.json");
    let study = path.exists();
    let s = if study {
        let result: StudyResult = pelvic_core::json::from_str_strict(&read_text(&path)?)
            .map_err(Error::strict_json(&path))?;
        if damped_optima(&result.stable_cases).is_empty() {
            return Err(Error::NoDampedOptima(dir.to_path_buf()));
        }
        check(set, &result.options.case, &result.stable_cases, log)?
    } else {
        let optima = design_files(dir)?;
        if optima.is_empty() {
            return Err(Error::NoDampedOptima(dir.to_path_buf()));
        }
        log(&format!(
            "{}: no study.json; the {} damped optima's design files on the default case",
            dir.display(),
            optima.len()
        ));
        check_designs(set, &Case::default(), &optima, log)?
    };
    write(dir, &s)?;
    write_markdown(dir, &s)?;
    if study {
        super::rewrite_report(dir)?;
    }
    Ok((s, study))
}
