//! A recorded run: the CSV that fmpy's `write_csv`, `packaging simulate` or a study writes
//! (a header row of variable names, `time` among them, then one row of numbers per sample).

use super::ViewError;

/// The samples of a run, column by column.
pub struct Run {
    pub names: Vec<String>,
    /// `columns[c][k]`: column `c` at sample `k`.
    pub columns: Vec<Vec<f64>>,
    /// Index of the `time` column.
    pub time: usize,
}

impl Run {
    pub fn parse(text: &str) -> Result<Run, ViewError> {
        let bad = |m: String| ViewError::Csv(m);
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let names: Vec<String> = reader
            .headers()
            .map_err(|e| bad(format!("cannot read the header row: {e}")))?
            .iter()
            .map(str::to_string)
            .collect();
        if names.iter().all(|n| n.is_empty()) {
            return Err(ViewError::EmptyRun("the CSV has no header row".into()));
        }
        let time = names
            .iter()
            .position(|n| n == "time")
            .ok_or_else(|| ViewError::MissingColumns(vec!["time".into()]))?;
        let mut columns = vec![Vec::new(); names.len()];
        for (k, record) in reader.records().enumerate() {
            let line = k + 2;
            let record = record.map_err(|e| bad(format!("line {line}: {e}")))?;
            for (c, cell) in record.iter().enumerate() {
                let v: f64 = cell.parse().map_err(|_| {
                    bad(format!(
                        "line {line}, column {}: '{cell}' is not a number",
                        names[c]
                    ))
                })?;
                columns[c].push(v);
            }
        }
        if columns[time].is_empty() {
            return Err(ViewError::EmptyRun(
                "the run has a header but no samples".into(),
            ));
        }
        let t = &columns[time];
        if let Some(k) = (1..t.len()).find(|&k| t[k] < t[k - 1] || !t[k].is_finite()) {
            return Err(bad(format!(
                "time goes back from {} to {} at line {}",
                t[k - 1],
                t[k],
                k + 2
            )));
        }
        Ok(Run {
            names,
            columns,
            time,
        })
    }

    pub fn len(&self) -> usize {
        self.columns[self.time].len()
    }

    pub fn column(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }
}

/// At most `max` sample indices evenly spread over `0..n`, the first and the last included.
pub fn frame_indices(n: usize, max: usize) -> Vec<usize> {
    let max = max.max(2);
    if n <= max {
        return (0..n).collect();
    }
    (0..max)
        .map(|i| ((i as f64) * (n - 1) as f64 / (max - 1) as f64).round() as usize)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_names_with_commas_are_one_column() {
        let run = Run::parse("\"time\",\"ee.R[1,1]\",q\n0,1,2\n0.5,3,4\n").unwrap();
        assert_eq!(run.names, ["time", "ee.R[1,1]", "q"]);
        assert_eq!(run.columns[1], [1.0, 3.0]);
        assert_eq!(run.len(), 2);
    }

    #[test]
    fn bad_runs_are_named() {
        let err = |t: &str| Run::parse(t).err().unwrap().to_string();
        assert!(err("").contains("no header"), "{}", err(""));
        assert!(err("time,q\n").contains("no samples"));
        assert!(err("q\n1\n").contains("time"));
        assert!(err("time,q\n0,x\n").contains("'x' is not a number"));
        assert!(err("time,q\n0,1\n0,1,2\n").contains("line 3"));
        assert!(err("time,q\n1,1\n0,1\n").contains("back"));
    }

    #[test]
    fn frames_span_the_run() {
        assert_eq!(frame_indices(3, 10), [0, 1, 2]);
        let f = frame_indices(30_001, 3000);
        assert_eq!((f.len(), f[0], *f.last().unwrap()), (3000, 0, 30_000));
        assert!(f.windows(2).all(|w| w[1] > w[0]));
    }
}
