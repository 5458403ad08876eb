//! OpenSim Storage files (`.mot`, `.sto`): the version-1 header (`version=1`, `nRows=`,
//! `nColumns=`, `inDegrees=yes|no`, free text, `endheader`) and the short header of older
//! files (a name line, `nRows`/`datarows`, `nColumns`/`datacolumns`, `range`, `endheader`);
//! tab- or space-separated columns in any order. No crate reads this format, so this small
//! reader does; it parses text (the application reads the file), and every error is one line
//! naming the line (1-based) and, for a value, the column.

use std::collections::HashMap;
use thiserror::Error;

/// Largest number of data rows or columns a Storage file may declare or hold: refused before
/// allocating (a 60 Hz trial of an hour has 216 000 rows).
pub const MAX_ROWS: usize = 2_000_000;
/// Largest number of columns.
pub const MAX_COLUMNS: usize = 10_000;

/// What is wrong with a Storage file.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum StorageError {
    /// No `endheader` line.
    #[error("no `endheader` line: not an OpenSim Storage file")]
    NoEndHeader,
    /// A header value that is not what its key needs.
    #[error("line {line}: header `{key}` has the value `{value}` ({expected})")]
    BadHeader {
        /// Line (1-based).
        line: usize,
        /// The key.
        key: String,
        /// Its value as written.
        value: String,
        /// What it must be.
        expected: &'static str,
    },
    /// No column labels after `endheader`.
    #[error("line {line}: no column labels after `endheader`")]
    NoLabels {
        /// Line (1-based).
        line: usize,
    },
    /// A column label given twice.
    #[error("line {line}: column `{label}` appears twice (columns {first} and {second})")]
    DuplicateLabel {
        /// Line (1-based).
        line: usize,
        /// The label.
        label: String,
        /// Its first column (1-based).
        first: usize,
        /// Its second column (1-based).
        second: usize,
    },
    /// The labels do not match the header's column count.
    #[error("line {line}: {got} column labels, but the header says nColumns={declared}")]
    LabelCount {
        /// Line (1-based).
        line: usize,
        /// Labels found.
        got: usize,
        /// nColumns of the header.
        declared: usize,
    },
    /// A data row with the wrong number of values.
    #[error("line {line}: {got} values, expected {expected} (one per column label)")]
    RowLength {
        /// Line (1-based).
        line: usize,
        /// Values found.
        got: usize,
        /// Column labels.
        expected: usize,
    },
    /// A value that is not a number.
    #[error("line {line}, column {column} (`{label}`): `{text}` is not a number")]
    NotANumber {
        /// Line (1-based).
        line: usize,
        /// Column (1-based).
        column: usize,
        /// The column's label.
        label: String,
        /// The text found.
        text: String,
    },
    /// The data rows do not match the header's row count.
    #[error("the header says nRows={declared} but the file holds {got} data rows")]
    RowCount {
        /// nRows of the header.
        declared: usize,
        /// Rows found.
        got: usize,
    },
    /// More rows or columns than a Storage file may hold.
    #[error("line {line}: {what} = {value} is more than the {limit} a Storage file may hold")]
    TooLarge {
        /// Line (1-based).
        line: usize,
        /// `nRows` or `nColumns`.
        what: &'static str,
        /// The value declared or found.
        value: usize,
        /// The limit.
        limit: usize,
    },
}

/// A Storage file: header facts, column labels and the rows of numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Storage {
    /// The name line of the header, if any (`Coordinates`, `subject01_walk1_grf.mot`).
    pub name: Option<String>,
    /// `inDegrees` of the header: `Some(true)` for `yes`, `None` when the header does not say.
    pub in_degrees: Option<bool>,
    /// Column labels in file order (the first is usually `time`).
    pub labels: Vec<String>,
    /// Data rows, one value per label, in file order.
    pub rows: Vec<Vec<f64>>,
    /// The file line (1-based) of each row, for error messages.
    pub row_lines: Vec<usize>,
    index: HashMap<String, usize>,
}

fn count(line: usize, key: &str, what: &'static str, value: &str) -> Result<usize, StorageError> {
    let n: usize = value.trim().parse().map_err(|_| StorageError::BadHeader {
        line,
        key: key.into(),
        value: value.trim().into(),
        expected: "a whole number",
    })?;
    let limit = if what == "nRows" {
        MAX_ROWS
    } else {
        MAX_COLUMNS
    };
    if n > limit {
        return Err(StorageError::TooLarge {
            line,
            what,
            value: n,
            limit,
        });
    }
    Ok(n)
}

impl Storage {
    /// Parse the text of a Storage file.
    pub fn parse(text: &str) -> Result<Storage, StorageError> {
        let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
        let (mut name, mut in_degrees, mut n_rows, mut n_cols) = (None, None, None, None);
        let mut found_end = false;
        let mut first = true;
        for (ln, raw) in lines.by_ref() {
            let l = raw.trim();
            if l.eq_ignore_ascii_case("endheader") {
                found_end = true;
                break;
            }
            let (key, value) = match l.split_once('=') {
                Some((k, v)) => (k.trim(), Some(v.trim())),
                None => match l.split_once(char::is_whitespace) {
                    Some((k, v)) => (k.trim(), Some(v.trim())),
                    None => (l, None),
                },
            };
            match (key.to_ascii_lowercase().as_str(), value) {
                ("nrows" | "datarows", Some(v)) => n_rows = Some(count(ln, key, "nRows", v)?),
                ("ncolumns" | "datacolumns", Some(v)) => {
                    n_cols = Some(count(ln, key, "nColumns", v)?)
                }
                ("indegrees", Some(v)) => {
                    in_degrees = Some(match v.to_ascii_lowercase().as_str() {
                        "yes" => true,
                        "no" => false,
                        _ => {
                            return Err(StorageError::BadHeader {
                                line: ln,
                                key: key.into(),
                                value: v.into(),
                                expected: "yes or no",
                            })
                        }
                    })
                }
                _ if first && !l.is_empty() && !l.contains('=') => name = Some(l.to_string()),
                // version, range, units and free text: nothing the data depends on.
                _ => {}
            }
            if !l.is_empty() {
                first = false;
            }
        }
        if !found_end {
            return Err(StorageError::NoEndHeader);
        }
        let mut lines = lines.filter(|(_, l)| !l.trim().is_empty());
        let (label_line, labels_text) = lines.next().ok_or(StorageError::NoLabels {
            line: text.lines().count() + 1,
        })?;
        let labels: Vec<String> = labels_text.split_whitespace().map(str::to_string).collect();
        if labels.len() > MAX_COLUMNS {
            return Err(StorageError::TooLarge {
                line: label_line,
                what: "nColumns",
                value: labels.len(),
                limit: MAX_COLUMNS,
            });
        }
        if let Some(declared) = n_cols {
            if declared != labels.len() {
                return Err(StorageError::LabelCount {
                    line: label_line,
                    got: labels.len(),
                    declared,
                });
            }
        }
        let mut index = HashMap::with_capacity(labels.len());
        for (j, lab) in labels.iter().enumerate() {
            if let Some(&i) = index.get(lab) {
                return Err(StorageError::DuplicateLabel {
                    line: label_line,
                    label: lab.clone(),
                    first: i + 1,
                    second: j + 1,
                });
            }
            index.insert(lab.clone(), j);
        }
        // A header's count is a claim: never reserve more rows than the text has lines.
        let capacity = n_rows.unwrap_or(0).min(text.lines().count());
        let mut rows = Vec::with_capacity(capacity);
        let mut row_lines = Vec::with_capacity(capacity);
        for (ln, l) in lines {
            if rows.len() == MAX_ROWS {
                return Err(StorageError::TooLarge {
                    line: ln,
                    what: "nRows",
                    value: rows.len() + 1,
                    limit: MAX_ROWS,
                });
            }
            let mut row = Vec::with_capacity(labels.len());
            for (j, tok) in l.split_whitespace().enumerate() {
                if j >= labels.len() {
                    return Err(StorageError::RowLength {
                        line: ln,
                        got: l.split_whitespace().count(),
                        expected: labels.len(),
                    });
                }
                row.push(tok.parse::<f64>().map_err(|_| StorageError::NotANumber {
                    line: ln,
                    column: j + 1,
                    label: labels[j].clone(),
                    text: tok.into(),
                })?);
            }
            if row.len() != labels.len() {
                return Err(StorageError::RowLength {
                    line: ln,
                    got: row.len(),
                    expected: labels.len(),
                });
            }
            rows.push(row);
            row_lines.push(ln);
        }
        if let Some(declared) = n_rows {
            if declared != rows.len() {
                return Err(StorageError::RowCount {
                    declared,
                    got: rows.len(),
                });
            }
        }
        Ok(Storage {
            name,
            in_degrees,
            labels,
            rows,
            row_lines,
            index,
        })
    }

    /// The column labelled `label`, if present.
    pub fn column(&self, label: &str) -> Option<Vec<f64>> {
        let j = *self.index.get(label)?;
        Some(self.rows.iter().map(|r| r[j]).collect())
    }

    /// Whether a column labelled `label` exists.
    pub fn has(&self, label: &str) -> bool {
        self.index.contains_key(label)
    }

    /// Write a version-1 Storage text (tab-separated, `inDegrees` as given): the format
    /// OpenSim's GUI loads as a motion.
    pub fn to_text(name: &str, in_degrees: bool, labels: &[&str], rows: &[Vec<f64>]) -> String {
        Self::to_text_with(name, in_degrees, &[], labels, rows)
    }

    /// [`Storage::to_text`] with `facts`, `key=value` header lines after `inDegrees` (OpenSim
    /// keeps them as the table's metadata).
    pub fn to_text_with(
        name: &str,
        in_degrees: bool,
        facts: &[(&str, String)],
        labels: &[&str],
        rows: &[Vec<f64>],
    ) -> String {
        let mut s = format!(
            "{name}\nversion=1\nnRows={}\nnColumns={}\ninDegrees={}\n",
            rows.len(),
            labels.len(),
            if in_degrees { "yes" } else { "no" }
        );
        for (k, v) in facts {
            s.push_str(&format!("{k}={v}\n"));
        }
        s.push_str("endheader\n");
        s.push_str(&labels.join("\t"));
        s.push('\n');
        for r in rows {
            let cells: Vec<String> = r.iter().map(|v| format!("{v:.10}")).collect();
            s.push_str(&cells.join("\t"));
            s.push('\n');
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const V1: &str = "Coordinates\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\n\nUnits are S.I.\nendheader\ntime\tb\ta\n 0.0\t1.5\t-2\n0.1   2.5  3e-1\n";

    #[test]
    fn a_version_1_file_reads_with_its_header_facts_and_any_column_order() {
        let s = Storage::parse(V1).unwrap();
        assert_eq!(s.name.as_deref(), Some("Coordinates"));
        assert_eq!(s.in_degrees, Some(true));
        assert_eq!(s.labels, ["time", "b", "a"]);
        assert_eq!(s.column("a").unwrap(), [-2.0, 0.3]);
        assert_eq!(s.column("b").unwrap(), [1.5, 2.5]);
        assert_eq!(s.row_lines, [10, 11]);
        assert!(s.column("c").is_none());
    }

    #[test]
    fn the_short_header_reads_without_in_degrees() {
        let s = Storage::parse(
            "walk.mot\ndatacolumns 2\ndatarows 1\nrange 0 1\nendheader\ntime y\n0 4\n",
        )
        .unwrap();
        assert_eq!(s.name.as_deref(), Some("walk.mot"));
        assert_eq!(s.in_degrees, None);
        assert_eq!(s.column("y").unwrap(), [4.0]);
        let s = Storage::parse("inDegrees=no\nendheader\ntime\n1\n").unwrap();
        assert_eq!(s.in_degrees, Some(false));
    }

    #[test]
    fn written_text_reads_back() {
        let rows = vec![vec![0.0, 1.25], vec![0.5, -3.0]];
        let t = Storage::to_text("run", true, &["time", "x"], &rows);
        let s = Storage::parse(&t).unwrap();
        assert_eq!(s.rows, rows);
        assert_eq!(s.in_degrees, Some(true));
    }

    #[test]
    fn malformed_files_get_one_line_errors_naming_line_and_column() {
        let cases: [(&str, &str); 9] = [
            ("time\n0\n", "no `endheader`"),
            (
                "inDegrees=maybe\nendheader\ntime\n0\n",
                "line 1: header `inDegrees`",
            ),
            ("nRows=x\nendheader\ntime\n0\n", "line 1: header `nRows`"),
            ("endheader\n\n", "no column labels"),
            (
                "endheader\ntime a a\n",
                "`a` appears twice (columns 2 and 3)",
            ),
            (
                "nColumns=3\nendheader\ntime a\n",
                "2 column labels, but the header says nColumns=3",
            ),
            (
                "endheader\ntime a\n0 1\n0.1\n",
                "line 4: 1 values, expected 2",
            ),
            (
                "endheader\ntime a\n0 1\n0.1 x1\n",
                "line 4, column 2 (`a`): `x1` is not a number",
            ),
            (
                "nRows=3\nendheader\ntime a\n0 1\n",
                "nRows=3 but the file holds 1 data rows",
            ),
        ];
        for (text, want) in cases {
            let e = Storage::parse(text).unwrap_err().to_string();
            assert!(e.contains(want), "{text:?}: {e}");
            assert!(!e.contains('\n'), "one line: {e}");
        }
        let e = Storage::parse("nRows=99999999999\nendheader\ntime\n").unwrap_err();
        assert!(matches!(e, StorageError::TooLarge { .. }), "{e}");
        let e = Storage::parse("endheader\ntime a\n0 1 2\n").unwrap_err();
        assert!(e.to_string().contains("line 3: 3 values"), "{e}");
    }
}
