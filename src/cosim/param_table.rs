//! Parameters written once, as data.
//!
//! A model's physical parameters live in a plain struct of the dynamics layer that has a
//! `Default`. A [`ParamTable`] declares every FMI parameter from one entry — its name, what it
//! is, its unit and range, and the field of that struct that holds its value — takes the start
//! value from the field's default, and reads the struct back from the parameter values. Names,
//! start values and the read-back cannot drift apart, and a model keeps no handle per field.

use super::interface::{InterfaceBuilder, ParamRef, Parameters, RealDecl};

/// Writes one parameter's value into its field.
type Setter<P> = Box<dyn Fn(&mut P, f64) + Send + Sync>;

/// The declared parameters of a parameter struct `P` and where each one's value goes.
pub struct ParamTable<P> {
    defaults: P,
    /// The struct the read-back starts from (its undeclared fields stay as they are here).
    base: Box<dyn Fn() -> P + Send + Sync>,
    entries: Vec<(ParamRef, Setter<P>)>,
}

impl<P: Default + Send + Sync + 'static> Default for ParamTable<P> {
    fn default() -> Self {
        Self::new()
    }
}

impl<P: Default + Send + Sync + 'static> ParamTable<P> {
    pub fn new() -> Self {
        ParamTable {
            defaults: P::default(),
            base: Box::new(P::default),
            entries: Vec::new(),
        }
    }
}

impl<P: Clone + Send + Sync + 'static> ParamTable<P> {
    /// A table whose start values (and undeclared fields) come from `defaults` rather than
    /// from a `Default`.
    pub fn with_defaults(defaults: P) -> Self {
        let base = defaults.clone();
        ParamTable {
            defaults,
            base: Box::new(move || base.clone()),
            entries: Vec::new(),
        }
    }
}

impl<P: Send + Sync + 'static> ParamTable<P> {
    /// Declares the real parameter `name` held by `field` (a field, an array element, ...),
    /// starting at the field's default; `kind` sets unit and range.
    pub fn real(
        &mut self,
        b: &mut InterfaceBuilder,
        name: &str,
        what: &str,
        kind: impl FnOnce(RealDecl<'_>) -> RealDecl<'_>,
        field: impl Fn(&mut P) -> &mut f64 + Send + Sync + 'static,
    ) -> ParamRef {
        let start = *field(&mut self.defaults);
        let r = kind(b.real(name, what)).start(start).parameter();
        self.entries.push((r, Box::new(move |p, v| *field(p) = v)));
        r
    }

    /// Declares the `N` elements of the array `field`, named by `pattern` with `{}` replaced by
    /// the 1-based index (`"base.angle[{}]"`, `"joint[{}].viscous"`); `what` and `kind` get the
    /// 0-based index.
    pub fn array<const N: usize>(
        &mut self,
        b: &mut InterfaceBuilder,
        pattern: &str,
        what: impl Fn(usize) -> String,
        kind: impl Fn(RealDecl<'_>, usize) -> RealDecl<'_>,
        field: fn(&mut P) -> &mut [f64; N],
    ) -> [ParamRef; N] {
        std::array::from_fn(|i| {
            let start = field(&mut self.defaults)[i];
            let d = b.real(pattern.replace("{}", &(i + 1).to_string()), what(i));
            let r = kind(d, i).start(start).parameter();
            self.entries
                .push((r, Box::new(move |p, v| field(p)[i] = v)));
            r
        })
    }

    /// The struct with every declared field set from `p` and every other field at its default.
    pub fn values(&self, p: &Parameters) -> P {
        let mut v = (self.base)();
        for (r, set) in &self.entries {
            set(&mut v, p.real(*r));
        }
        v
    }
}

/// Unit and range of the usual kinds of parameter, for [`ParamTable::real`] and
/// [`ParamTable::array`].
pub mod kind {
    use crate::cosim::interface::RealDecl;

    /// m.
    pub fn length(d: RealDecl<'_>) -> RealDecl<'_> {
        d.unit("m")
    }
    /// rad, shown in deg.
    pub fn angle(d: RealDecl<'_>) -> RealDecl<'_> {
        d.angle()
    }
    /// kg, not negative.
    pub fn mass(d: RealDecl<'_>) -> RealDecl<'_> {
        d.unit("kg").min(0.0)
    }
    /// kg·m², not negative (a moment of inertia).
    pub fn inertia(d: RealDecl<'_>) -> RealDecl<'_> {
        d.unit("kg.m2").min(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::interface::{Kind, Slot};

    #[derive(Default, Debug, PartialEq)]
    struct Arm {
        length: f64,
        masses: [f64; 2],
        spare: f64,
    }

    #[test]
    fn declares_each_field_once_and_reads_it_back() {
        let mut b = InterfaceBuilder::new("T", "T", "test");
        let mut t = ParamTable::<Arm>::new();
        t.defaults.length = 0.5;
        t.defaults.masses = [1.0, 2.0];
        t.real(
            &mut b,
            "length",
            "arm length",
            |d| d.unit("m"),
            |a| &mut a.length,
        );
        t.array(
            &mut b,
            "mass[{}]",
            |i| format!("mass {}", i + 1),
            |d, _| d.unit("kg").min(0.0),
            |a| &mut a.masses,
        );
        let iface = b.finish();
        for (name, start) in [("length", 0.5), ("mass[1]", 1.0), ("mass[2]", 2.0)] {
            let v = iface
                .variable(iface.value_reference(name).unwrap())
                .unwrap();
            assert!(
                matches!(v.kind, Kind::Real { start: Some(s), .. } if s == start),
                "{name}"
            );
        }
        let mut values = iface.start_values();
        let Slot::RealParam(slot) = iface
            .variable(iface.value_reference("mass[2]").unwrap())
            .unwrap()
            .slot
        else {
            panic!("mass[2] is a real parameter")
        };
        values.real[slot] = 7.0;
        let arm = t.values(&Parameters {
            real: &values.real,
            int: &values.int,
            boolean: &values.boolean,
        });
        // Arm::default() has length 0: the read-back is the declared start, not the default.
        assert_eq!(
            arm,
            Arm {
                length: 0.5,
                masses: [1.0, 7.0],
                spare: 0.0
            }
        );
    }
}
