//! The variables a co-simulation unit exposes: names, kinds, units, start values.
//!
//! A model declares its variables once through [`InterfaceBuilder`] and gets typed handles back
//! ([`ParamRef`], [`InputRef`], [`OutputRef`], …) that index dense value arrays on the hot path.
//! The FMI layer turns an [`Interface`] into `modelDescription.xml` and maps value references
//! onto the same slots, so the binary and the XML are generated from one source.

use std::collections::HashMap;

/// FMI causality of a variable (FMI 2.0 §2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Independent,
    /// A continuous state or its derivative (FMI 2.0 Model Exchange exposes both).
    Local,
}

/// FMI variability of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Base type and type-specific attributes of a variable.
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    Real {
        unit: Option<&'static str>,
        display_unit: Option<&'static str>,
        min: Option<f64>,
        max: Option<f64>,
        start: Option<f64>,
    },
    Integer {
        min: Option<i64>,
        max: Option<i64>,
        start: i64,
    },
    Boolean {
        start: bool,
    },
    /// An integer restricted to named items; `type_index` points into [`Interface::enumerations`].
    Enumeration {
        type_index: usize,
        start: i64,
    },
}

/// Where the value of a variable lives inside a running unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    Time,
    RealParam(usize),
    IntParam(usize),
    BoolParam(usize),
    Input(usize),
    Output(usize),
    Calculated(usize),
    /// Continuous state `i`.
    State(usize),
    /// Time derivative of continuous state `i`.
    Derivative(usize),
}

/// What an output depends on directly (without going through the state).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Feedthrough {
    /// Depends on the inputs only through the state: no algebraic loop through this output.
    None,
    /// Depends directly on the listed inputs (indices into the input array).
    Inputs(Vec<usize>),
}

/// One declared variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub kind: Kind,
    pub slot: Slot,
    /// Only for outputs and state derivatives: the inputs they depend on directly.
    pub feedthrough: Feedthrough,
    /// Only for outputs and state derivatives: the states (indices into the state vector)
    /// they depend on; `None` is every state.
    pub state_deps: Option<Vec<usize>>,
    /// Only for a state derivative: the value reference of its state.
    pub derivative_of: Option<usize>,
}

/// A named unit with its SI decomposition, for the `UnitDefinitions` of the XML.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitDef {
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub base: [i8; 8],
    /// Display units: (name, factor) with `value_display = factor * value_si`.
    pub display: Vec<(&'static str, f64)>,
}

/// An enumeration type: name and (item name, description) in value order starting at 1.
#[derive(Debug, Clone, PartialEq)]
pub struct EnumerationType {
    pub name: String,
    pub items: Vec<(String, String)>,
}

macro_rules! handle {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub struct $name(pub usize);
    };
}
handle!(
    /// A real parameter: index into the real parameter array.
    ParamRef
);
handle!(
    /// An integer or enumeration parameter.
    IntParamRef
);
handle!(
    /// A boolean parameter.
    BoolParamRef
);
handle!(
    /// A real input: index into the input array.
    InputRef
);
handle!(
    /// A real output: index into the output array.
    OutputRef
);
handle!(
    /// A calculated parameter: index into the calculated-parameter array.
    CalcRef
);
handle!(
    /// A continuous state: index into the state vector.
    StateRef
);

/// The complete, immutable interface of a unit.
#[derive(Debug, Clone)]
pub struct Interface {
    pub model_identifier: String,
    pub model_name: String,
    pub description: String,
    pub variables: Vec<Variable>,
    pub enumerations: Vec<EnumerationType>,
    pub default_experiment: DefaultExperiment,
    pub n_real_params: usize,
    pub n_int_params: usize,
    pub n_bool_params: usize,
    pub n_inputs: usize,
    pub n_outputs: usize,
    pub n_calculated: usize,
    /// Continuous states; their variables follow every other variable.
    pub n_states: usize,
    /// The model evaluates exact directional derivatives (`Model::directional_derivative`).
    pub provides_directional_derivative: bool,
    by_name: HashMap<String, usize>,
}

/// `DefaultExperiment` of the model description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

impl Interface {
    /// Value reference of a variable = its index in `variables`.
    pub fn variable(&self, vr: u32) -> Option<&Variable> {
        self.variables.get(vr as usize)
    }

    pub fn value_reference(&self, name: &str) -> Option<u32> {
        self.by_name.get(name).map(|&i| i as u32)
    }

    /// Start values of the parameters in slot order, as the unit starts (and resets) with.
    pub fn start_values(&self) -> StartValues {
        let mut s = StartValues {
            real: vec![0.0; self.n_real_params],
            int: vec![0; self.n_int_params],
            boolean: vec![false; self.n_bool_params],
            inputs: vec![0.0; self.n_inputs],
        };
        for v in &self.variables {
            match (&v.kind, v.slot) {
                (Kind::Real { start, .. }, Slot::RealParam(i)) => s.real[i] = start.unwrap_or(0.0),
                (Kind::Real { start, .. }, Slot::Input(i)) => s.inputs[i] = start.unwrap_or(0.0),
                (Kind::Integer { start, .. }, Slot::IntParam(i))
                | (Kind::Enumeration { start, .. }, Slot::IntParam(i)) => s.int[i] = *start,
                (Kind::Boolean { start }, Slot::BoolParam(i)) => s.boolean[i] = *start,
                _ => {}
            }
        }
        s
    }

    pub fn outputs(&self) -> impl Iterator<Item = (usize, &Variable)> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
    }

    pub fn inputs(&self) -> impl Iterator<Item = (usize, &Variable)> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Input)
    }

    /// Variable index of the input with input slot `i`.
    pub fn input_variable(&self, i: usize) -> Option<usize> {
        self.variables.iter().position(|v| v.slot == Slot::Input(i))
    }

    /// Variable index of continuous state `i`.
    pub fn state_variable(&self, i: usize) -> Option<usize> {
        self.variables.iter().position(|v| v.slot == Slot::State(i))
    }

    /// Variable index of the derivative of continuous state `i`.
    pub fn derivative_variable(&self, i: usize) -> Option<usize> {
        self.variables
            .iter()
            .position(|v| v.slot == Slot::Derivative(i))
    }

    /// Checks FMI's structural rules (FMI 2.0 §2.2.7, Table of causality/variability/initial):
    /// unique names, legal combinations, start values where `initial` requires them, finite
    /// bounds that contain the start value. Returns every violation found.
    pub fn check_rules(&self) -> Result<(), Vec<String>> {
        let mut errs = Vec::new();
        let mut seen = HashMap::new();
        for (vr, v) in self.variables.iter().enumerate() {
            if let Some(prev) = seen.insert(v.name.as_str(), vr) {
                errs.push(format!(
                    "variable name '{}' used by vr {prev} and {vr}",
                    v.name
                ));
            }
            use Causality as C;
            use Variability as V;
            let legal = matches!(
                (v.causality, v.variability, v.initial),
                (C::Parameter, V::Fixed | V::Tunable, Some(Initial::Exact))
                    | (
                        C::CalculatedParameter,
                        V::Fixed | V::Tunable,
                        Some(Initial::Calculated | Initial::Approx)
                    )
                    | (C::Input, V::Continuous | V::Discrete, None)
                    | (
                        C::Output,
                        V::Continuous | V::Discrete,
                        Some(Initial::Calculated | Initial::Exact)
                    )
                    | (C::Independent, V::Continuous, None)
                    | (C::Local, V::Continuous, Some(Initial::Calculated))
            );
            if !legal {
                errs.push(format!(
                    "{}: illegal causality/variability/initial {:?}/{:?}/{:?}",
                    v.name, v.causality, v.variability, v.initial
                ));
            }
            let needs_start = matches!(v.causality, C::Parameter | C::Input);
            if let Kind::Real {
                start, min, max, ..
            } = &v.kind
            {
                if needs_start && start.is_none() {
                    errs.push(format!(
                        "{}: a {:?} needs a start value",
                        v.name, v.causality
                    ));
                }
                if let Some(s) = start {
                    if !s.is_finite() || min.is_some_and(|m| *s < m) || max.is_some_and(|m| *s > m)
                    {
                        errs.push(format!("{}: start {s} outside [{min:?}, {max:?}]", v.name));
                    }
                }
                if v.causality == C::Output && start.is_some() && v.initial != Some(Initial::Exact)
                {
                    errs.push(format!(
                        "{}: calculated output must not have a start",
                        v.name
                    ));
                }
            }
            if let Kind::Enumeration { type_index, start } = &v.kind {
                match self.enumerations.get(*type_index) {
                    Some(e) if *start >= 1 && (*start as usize) <= e.items.len() => {}
                    _ => errs.push(format!("{}: enumeration start out of range", v.name)),
                }
            }
            let has_deps = v.causality == C::Output || matches!(v.slot, Slot::Derivative(_));
            if let Feedthrough::Inputs(list) = &v.feedthrough {
                if !has_deps || list.iter().any(|&i| i >= self.n_inputs) {
                    errs.push(format!("{}: bad feedthrough list", v.name));
                }
            }
            if let Some(list) = &v.state_deps {
                if !has_deps || list.iter().any(|&i| i >= self.n_states) {
                    errs.push(format!("{}: bad state dependency list", v.name));
                }
            }
        }
        if errs.is_empty() {
            Ok(())
        } else {
            Err(errs)
        }
    }
}

/// Values of every parameter and input, in slot order.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StartValues {
    pub real: Vec<f64>,
    pub int: Vec<i64>,
    pub boolean: Vec<bool>,
    pub inputs: Vec<f64>,
}

/// Read access to parameter values for a model's constructor.
pub struct Parameters<'a> {
    pub real: &'a [f64],
    pub int: &'a [i64],
    pub boolean: &'a [bool],
}

impl Parameters<'_> {
    pub fn real(&self, p: ParamRef) -> f64 {
        self.real[p.0]
    }
    pub fn reals<const N: usize>(&self, p: &[ParamRef; N]) -> [f64; N] {
        p.map(|r| self.real[r.0])
    }
    pub fn int(&self, p: IntParamRef) -> i64 {
        self.int[p.0]
    }
    pub fn boolean(&self, p: BoolParamRef) -> bool {
        self.boolean[p.0]
    }
}

/// Declares the variables of one unit, in the order that fixes their value references.
pub struct InterfaceBuilder {
    iface: Interface,
    states: Vec<StateDecl>,
}

/// A continuous state as declared; its two variables are added by `finish`, after every
/// other variable, so that declaring states moves no existing value reference.
struct StateDecl {
    name: String,
    description: String,
    unit: Option<&'static str>,
    derivative_unit: Option<&'static str>,
    /// States and inputs its derivative depends on; `None` is every state and input.
    depends: Option<(Vec<usize>, Vec<usize>)>,
}

/// A real variable under construction; finish it with `.parameter()`, `.input()`, `.output()`
/// or `.calculated()`.
#[must_use]
pub struct RealDecl<'a> {
    b: &'a mut InterfaceBuilder,
    name: String,
    description: String,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    min: Option<f64>,
    max: Option<f64>,
    start: Option<f64>,
    tunable: bool,
    discrete: bool,
    state_deps: Option<Vec<usize>>,
}

impl RealDecl<'_> {
    /// An output that depends on these states only (the default is every state).
    pub fn of_states(mut self, states: &[StateRef]) -> Self {
        self.state_deps = Some(states.iter().map(|s| s.0).collect());
        self
    }
    pub fn unit(mut self, u: &'static str) -> Self {
        self.unit = Some(u);
        self
    }
    /// Angles: SI unit rad shown in deg by tools that honour displayUnit.
    pub fn angle(self) -> Self {
        self.unit("rad").display("deg")
    }
    pub fn display(mut self, u: &'static str) -> Self {
        self.display_unit = Some(u);
        self
    }
    pub fn min(mut self, m: f64) -> Self {
        self.min = Some(m);
        self
    }
    pub fn max(mut self, m: f64) -> Self {
        self.max = Some(m);
        self
    }
    pub fn start(mut self, s: f64) -> Self {
        self.start = Some(s);
        self
    }
    pub fn describe(mut self, text: impl Into<String>) -> Self {
        self.description = text.into();
        self
    }
    pub fn tunable(mut self) -> Self {
        self.tunable = true;
        self
    }
    pub fn discrete(mut self) -> Self {
        self.discrete = true;
        self
    }

    fn finish(
        self,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        slot: Slot,
        feedthrough: Feedthrough,
    ) {
        let kind = Kind::Real {
            unit: self.unit,
            display_unit: self.display_unit,
            min: self.min,
            max: self.max,
            start: self.start,
        };
        self.b.push(Variable {
            name: self.name,
            description: self.description,
            causality,
            variability,
            initial,
            kind,
            slot,
            feedthrough,
            state_deps: self.state_deps,
            derivative_of: None,
        });
    }

    /// A parameter set before initialisation (`fixed`), or at communication points (`tunable`).
    pub fn parameter(self) -> ParamRef {
        let i = self.b.iface.n_real_params;
        self.b.iface.n_real_params += 1;
        let var = if self.tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        };
        self.finish(
            Causality::Parameter,
            var,
            Some(Initial::Exact),
            Slot::RealParam(i),
            Feedthrough::None,
        );
        ParamRef(i)
    }

    pub fn input(mut self) -> InputRef {
        let i = self.b.iface.n_inputs;
        self.b.iface.n_inputs += 1;
        self.start.get_or_insert(0.0);
        let var = if self.discrete {
            Variability::Discrete
        } else {
            Variability::Continuous
        };
        self.finish(
            Causality::Input,
            var,
            None,
            Slot::Input(i),
            Feedthrough::None,
        );
        InputRef(i)
    }

    /// An output that depends on the inputs only through the state.
    pub fn output(self) -> OutputRef {
        self.output_fed_by(&[])
    }

    /// An output that depends directly on the listed inputs (e.g. accelerations on torques).
    pub fn output_fed_by(self, inputs: &[InputRef]) -> OutputRef {
        let i = self.b.iface.n_outputs;
        self.b.iface.n_outputs += 1;
        let ft = if inputs.is_empty() {
            Feedthrough::None
        } else {
            Feedthrough::Inputs(inputs.iter().map(|r| r.0).collect())
        };
        let var = if self.discrete {
            Variability::Discrete
        } else {
            Variability::Continuous
        };
        self.finish(
            Causality::Output,
            var,
            Some(Initial::Calculated),
            Slot::Output(i),
            ft,
        );
        OutputRef(i)
    }

    /// A value derived from the parameters at initialisation (natural frequencies, home height).
    pub fn calculated(self) -> CalcRef {
        let i = self.b.iface.n_calculated;
        self.b.iface.n_calculated += 1;
        self.finish(
            Causality::CalculatedParameter,
            Variability::Fixed,
            Some(Initial::Calculated),
            Slot::Calculated(i),
            Feedthrough::None,
        );
        CalcRef(i)
    }
}

impl InterfaceBuilder {
    pub fn new(model_identifier: &str, model_name: &str, description: &str) -> Self {
        let mut b = InterfaceBuilder {
            iface: Interface {
                model_identifier: model_identifier.to_string(),
                model_name: model_name.to_string(),
                description: description.to_string(),
                variables: Vec::new(),
                enumerations: Vec::new(),
                default_experiment: DefaultExperiment {
                    start_time: 0.0,
                    stop_time: 1.0,
                    tolerance: 1e-6,
                    step_size: 1e-3,
                },
                n_real_params: 0,
                n_int_params: 0,
                n_bool_params: 0,
                n_inputs: 0,
                n_outputs: 0,
                n_calculated: 0,
                n_states: 0,
                provides_directional_derivative: false,
                by_name: HashMap::new(),
            },
            states: Vec::new(),
        };
        b.push(Variable {
            name: "time".into(),
            description: "simulation time".into(),
            causality: Causality::Independent,
            variability: Variability::Continuous,
            initial: None,
            kind: Kind::Real {
                unit: Some("s"),
                display_unit: None,
                min: None,
                max: None,
                start: None,
            },
            slot: Slot::Time,
            feedthrough: Feedthrough::None,
            state_deps: None,
            derivative_of: None,
        });
        b
    }

    /// Declares continuous state number `n_states` (the model's state vector order): the
    /// variable `state.{name}` and its derivative `der(state.{name})`. Its derivative depends
    /// on every state and input unless [`Self::derivative_depends`] says less.
    pub fn state(
        &mut self,
        name: &str,
        description: impl Into<String>,
        unit: Option<&'static str>,
        derivative_unit: Option<&'static str>,
    ) -> StateRef {
        self.states.push(StateDecl {
            name: format!("state.{name}"),
            description: description.into(),
            unit,
            derivative_unit,
            depends: None,
        });
        StateRef(self.states.len() - 1)
    }

    /// The states and inputs the derivative of `s` depends on (its ModelStructure entry).
    pub fn derivative_depends(&mut self, s: StateRef, states: &[StateRef], inputs: &[InputRef]) {
        self.states[s.0].depends = Some((
            states.iter().map(|r| r.0).collect(),
            inputs.iter().map(|r| r.0).collect(),
        ));
    }

    fn push(&mut self, v: Variable) {
        let idx = self.iface.variables.len();
        self.iface.by_name.insert(v.name.clone(), idx);
        self.iface.variables.push(v);
    }

    pub fn real(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
    ) -> RealDecl<'_> {
        RealDecl {
            b: self,
            name: name.into(),
            description: description.into(),
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            start: None,
            tunable: false,
            discrete: false,
            state_deps: None,
        }
    }

    /// `N` real variables `name[1]..name[N]` sharing one declaration: element `i` (0-based)
    /// is described by `what` with every `{}` replaced by `i + 1`, and `decl` gets `i` and the
    /// fresh declaration and finishes it (unit, range, start, causality). The one array
    /// helper: every array of the models is declared through it.
    pub fn real_array<T, const N: usize>(
        &mut self,
        name: &str,
        what: &str,
        mut decl: impl FnMut(usize, RealDecl<'_>) -> T,
    ) -> [T; N] {
        std::array::from_fn(|i| {
            let n = (i + 1).to_string();
            let d = self.real(format!("{name}[{n}]"), what.replace("{}", &n));
            decl(i, d)
        })
    }

    pub fn integer_parameter(
        &mut self,
        name: &str,
        description: &str,
        start: i64,
        min: Option<i64>,
        max: Option<i64>,
    ) -> IntParamRef {
        let i = self.iface.n_int_params;
        self.iface.n_int_params += 1;
        self.push(Variable {
            name: name.into(),
            description: description.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::Integer { min, max, start },
            slot: Slot::IntParam(i),
            feedthrough: Feedthrough::None,
            state_deps: None,
            derivative_of: None,
        });
        IntParamRef(i)
    }

    pub fn boolean_parameter(
        &mut self,
        name: &str,
        description: &str,
        start: bool,
    ) -> BoolParamRef {
        let i = self.iface.n_bool_params;
        self.iface.n_bool_params += 1;
        self.push(Variable {
            name: name.into(),
            description: description.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::Boolean { start },
            slot: Slot::BoolParam(i),
            feedthrough: Feedthrough::None,
            state_deps: None,
            derivative_of: None,
        });
        BoolParamRef(i)
    }

    /// An enumeration parameter; `items` are (name, description), values count from 1.
    pub fn enumeration_parameter(
        &mut self,
        name: &str,
        description: &str,
        type_name: &str,
        items: &[(&str, &str)],
        start: i64,
    ) -> IntParamRef {
        let type_index = match self
            .iface
            .enumerations
            .iter()
            .position(|e| e.name == type_name)
        {
            Some(t) => t,
            None => {
                self.iface.enumerations.push(EnumerationType {
                    name: type_name.into(),
                    items: items
                        .iter()
                        .map(|(n, d)| (n.to_string(), d.to_string()))
                        .collect(),
                });
                self.iface.enumerations.len() - 1
            }
        };
        let i = self.iface.n_int_params;
        self.iface.n_int_params += 1;
        self.push(Variable {
            name: name.into(),
            description: description.into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::Enumeration { type_index, start },
            slot: Slot::IntParam(i),
            feedthrough: Feedthrough::None,
            state_deps: None,
            derivative_of: None,
        });
        IntParamRef(i)
    }

    pub fn default_experiment(&mut self, stop_time: f64, step_size: f64) {
        self.iface.default_experiment.stop_time = stop_time;
        self.iface.default_experiment.step_size = step_size;
    }

    pub fn finish(mut self) -> Interface {
        let states = std::mem::take(&mut self.states);
        let first = self.iface.variables.len();
        let n = states.len();
        self.iface.n_states = n;
        let variable = |name: String, description: String, unit, slot| Variable {
            name,
            description,
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            kind: Kind::Real {
                unit,
                display_unit: None,
                min: None,
                max: None,
                start: None,
            },
            slot,
            feedthrough: Feedthrough::None,
            state_deps: None,
            derivative_of: None,
        };
        for (i, s) in states.iter().enumerate() {
            let v = variable(
                s.name.clone(),
                s.description.clone(),
                s.unit,
                Slot::State(i),
            );
            self.push(v);
        }
        for (i, s) in states.into_iter().enumerate() {
            let mut v = variable(
                format!("der({})", s.name),
                format!("time derivative of {}", s.name),
                s.derivative_unit,
                Slot::Derivative(i),
            );
            let (st, inputs) = s
                .depends
                .unwrap_or_else(|| ((0..n).collect(), (0..self.iface.n_inputs).collect()));
            v.state_deps = Some(st);
            v.feedthrough = if inputs.is_empty() {
                Feedthrough::None
            } else {
                Feedthrough::Inputs(inputs)
            };
            v.derivative_of = Some(first + i);
            self.push(v);
        }
        self.iface
    }
}
