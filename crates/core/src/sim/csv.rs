//! Trajectory CSV: one row per output instant, SI units (seconds, radians, N, N·m, m). The
//! columns are `time` and every [`Output`], named as the co-simulation outputs, then the
//! CSV's own [`Output::csv_extra`] (spring length rates, the device's net force).

use crate::sim::{Output, Outputs};
use std::fmt::Write;

/// Column names of [`trajectory_csv`] for `rods` springs.
pub fn header(rods: usize) -> Vec<String> {
    std::iter::once("time".to_string())
        .chain(
            Output::all(rods)
                .into_iter()
                .chain(Output::csv_extra(rods))
                .map(Output::name),
        )
        .collect()
}

/// The CSV text (header row first). Units: `time` s, then each output's unit (see
/// [`Output::unit`]); `stance.side` 1 = right, 2 = left.
pub fn trajectory_csv(rows: &[Outputs]) -> String {
    let rods = rows.first().map(|o| o.springs.len()).unwrap_or(0);
    let columns: Vec<Output> = Output::all(rods)
        .into_iter()
        .chain(Output::csv_extra(rods))
        .collect();
    let mut s = header(rods).join(",");
    s.push('\n');
    for o in rows {
        let _ = write!(s, "{:e}", o.t);
        for c in &columns {
            let v = c.value(o);
            if c.is_integer() {
                let _ = write!(s, ",{}", v as i32);
            } else {
                let _ = write!(s, ",{v:e}");
            }
        }
        s.push('\n');
    }
    s
}
