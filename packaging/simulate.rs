//! In-process simulation of one model through the co-simulation driver (the `Unit` trait),
//! bypassing the C ABI: the reference the FMU in a master is compared against.

use robofmu::cosim::interface::Kind;
use robofmu::cosim::{StepOutcome, Unit};

/// A CSV table with a header row.
pub struct Table {
    pub header: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

pub fn read_table(p: &std::path::Path) -> Result<Table, String> {
    let text = std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?;
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<String> = lines
        .next()
        .ok_or("empty input table")?
        .split(',')
        .map(|s| s.trim().trim_matches('"').to_string())
        .collect();
    let mut rows = Vec::new();
    for (k, l) in lines.enumerate() {
        let r: Result<Vec<f64>, _> = l.split(',').map(|s| s.trim().parse::<f64>()).collect();
        let r = r.map_err(|e| format!("input row {}: {e}", k + 2))?;
        if r.len() != header.len() {
            return Err(format!(
                "input row {} has {} columns, header {}",
                k + 2,
                r.len(),
                header.len()
            ));
        }
        rows.push(r);
    }
    if header.first().map(String::as_str) != Some("time") {
        return Err("the first input column must be `time`".into());
    }
    Ok(Table { header, rows })
}

/// Value of column `c` held from the last row at or before `t` (zero-order hold).
fn held(t: &Table, c: usize, time: f64) -> f64 {
    let mut v = t.rows.first().map_or(0.0, |r| r[c]);
    for r in &t.rows {
        if r[0] <= time + 1e-12 {
            v = r[c];
        } else {
            break;
        }
    }
    v
}

pub fn simulate(
    model: &str,
    input: Option<&Table>,
    set: &[String],
    stop: f64,
    step: f64,
    tolerance: Option<f64>,
    outputs: &[String],
) -> Result<String, String> {
    let e = robofmu::catalog()
        .iter()
        .find(|e| e.interface.model_identifier == model)
        .ok_or_else(|| format!("no model {model}"))?;
    let iface = e.interface;
    let vr = |n: &str| {
        iface
            .value_reference(n)
            .map(|v| v as usize)
            .ok_or_else(|| format!("no variable {n}"))
    };
    let mut u: Box<dyn Unit> = e.instantiate();
    u.setup_experiment(tolerance, 0.0, Some(stop));
    for s in set {
        let (n, v) = s
            .split_once('=')
            .ok_or_else(|| format!("--set {s}: expected name=value"))?;
        let r = vr(n)?;
        match iface.variables[r].kind {
            Kind::Real { .. } => u.set_real(
                r,
                v.parse().map_err(|_| format!("--set {s}: not a number"))?,
            )?,
            Kind::Boolean { .. } => u.set_boolean(r, v == "true" || v == "1")?,
            _ => u.set_integer(
                r,
                v.parse()
                    .map_err(|_| format!("--set {s}: not an integer"))?,
            )?,
        }
    }
    let in_cols: Vec<(usize, usize)> = match input {
        Some(t) => t.header[1..]
            .iter()
            .enumerate()
            .map(|(k, n)| vr(n).map(|r| (k + 1, r)))
            .collect::<Result<_, _>>()?,
        None => vec![],
    };
    let apply = |u: &mut Box<dyn Unit>, t: f64| -> Result<(), String> {
        if let Some(tab) = input {
            for &(c, r) in &in_cols {
                u.set_real(r, held(tab, c, t))?;
            }
        }
        Ok(())
    };
    apply(&mut u, 0.0)?;
    u.exit_initialization()?;
    let names: Vec<String> = if outputs.is_empty() {
        iface.outputs().map(|(_, v)| v.name.clone()).collect()
    } else {
        outputs.to_vec()
    };
    let out_vr: Vec<usize> = names.iter().map(|n| vr(n)).collect::<Result<_, _>>()?;
    // RFC 4180 quoting: names like `ee.R[1,2]` hold a comma.
    let quoted: Vec<String> = names
        .iter()
        .map(|n| match n.contains([',', '"']) {
            true => format!("\"{}\"", n.replace('"', "\"\"")),
            false => n.clone(),
        })
        .collect();
    let mut csv = format!("time,{}\n", quoted.join(","));
    let n = (stop / step).round() as usize;
    let mut row = |u: &mut Box<dyn Unit>, t: f64| -> Result<(), String> {
        let vals: Vec<String> = out_vr
            .iter()
            .map(|&r| u.get_real(r).map(|v| format!("{v:?}")))
            .collect::<Result<_, _>>()?;
        csv.push_str(&format!("{t:?},{}\n", vals.join(",")));
        Ok(())
    };
    row(&mut u, 0.0)?;
    for k in 0..n {
        let t = k as f64 * step;
        apply(&mut u, t)?;
        if let StepOutcome::Discard { reason, .. } = u.do_step(t, step) {
            return Err(format!("step at t = {t} discarded: {reason}"));
        }
        row(&mut u, (k + 1) as f64 * step)?;
    }
    Ok(csv)
}
