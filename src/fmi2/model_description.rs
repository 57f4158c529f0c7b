//! `modelDescription.xml` written from an [`Interface`], with the GUID derived from its content.
//!
//! The XML is produced by serde + quick-xml from structs that mirror the FMI 2.0 schema
//! (fmi2ModelDescription.xsd), so that the file is well-formed by construction and every
//! attribute name appears once in the code.

use super::logger::CATEGORIES;
use crate::cosim::interface::{
    Causality, Feedthrough, Initial, Interface, Kind, Slot, Variability,
};
use serde::Serialize;

/// Fixed text of `generationTool`.
pub const GENERATION_TOOL: &str = concat!("robofmu ", env!("CARGO_PKG_VERSION"));

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Fmd<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'a str,
    #[serde(rename = "@modelName")]
    model_name: &'a str,
    #[serde(rename = "@guid")]
    guid: &'a str,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "@author")]
    author: &'a str,
    #[serde(rename = "@version")]
    version: &'a str,
    #[serde(rename = "@license")]
    license: &'a str,
    #[serde(rename = "@generationTool")]
    generation_tool: &'a str,
    #[serde(rename = "@generationDateAndTime")]
    generation_date_and_time: &'a str,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'a str,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: u32,
    #[serde(rename = "ModelExchange")]
    model_exchange: ModelExchange<'a>,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation<'a>,
    #[serde(rename = "UnitDefinitions")]
    units: UnitDefinitions,
    #[serde(
        rename = "TypeDefinitions",
        skip_serializing_if = "TypeDefinitions::is_empty"
    )]
    types: TypeDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

/// FMI 2.0 §3.3: the same binary and modelIdentifier serve both interfaces.
#[derive(Serialize)]
struct ModelExchange<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    /// Needed: it checks the state's domain and asks for the event that projects it.
    #[serde(rename = "@completedIntegratorStepNotNeeded")]
    completed_step_not_needed: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_management: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct CoSimulation<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_management: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<UnitXml>,
}

#[derive(Serialize)]
struct UnitXml {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "BaseUnit")]
    base: BaseUnit,
    #[serde(rename = "DisplayUnit", skip_serializing_if = "Vec::is_empty")]
    display: Vec<DisplayUnit>,
}

#[derive(Serialize, Default)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none")]
    kg: Option<i8>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none")]
    m: Option<i8>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none")]
    s: Option<i8>,
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none")]
    a: Option<i8>,
    #[serde(rename = "@K", skip_serializing_if = "Option::is_none")]
    k: Option<i8>,
    #[serde(rename = "@mol", skip_serializing_if = "Option::is_none")]
    mol: Option<i8>,
    #[serde(rename = "@cd", skip_serializing_if = "Option::is_none")]
    cd: Option<i8>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none")]
    rad: Option<i8>,
}

#[derive(Serialize)]
struct DisplayUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@factor")]
    factor: String,
}

#[derive(Serialize, Default)]
struct TypeDefinitions {
    #[serde(rename = "SimpleType")]
    types: Vec<SimpleType>,
}

impl TypeDefinitions {
    fn is_empty(&self) -> bool {
        self.types.is_empty()
    }
}

#[derive(Serialize)]
struct SimpleType {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "Enumeration")]
    enumeration: EnumerationXml,
}

#[derive(Serialize)]
struct EnumerationXml {
    #[serde(rename = "Item")]
    items: Vec<Item>,
}

#[derive(Serialize)]
struct Item {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@value")]
    value: i64,
    #[serde(rename = "@description")]
    description: String,
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start: String,
    #[serde(rename = "@stopTime")]
    stop: String,
    #[serde(rename = "@tolerance")]
    tolerance: String,
    #[serde(rename = "@stepSize")]
    step: String,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: usize,
    #[serde(rename = "@description", skip_serializing_if = "String::is_empty")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "$value")]
    kind: KindXml,
}

#[derive(Serialize)]
enum KindXml {
    Real {
        #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
        unit: Option<String>,
        #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
        display_unit: Option<String>,
        #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
        min: Option<String>,
        #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
        max: Option<String>,
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<String>,
        /// 1-based index of the state this variable is the derivative of.
        #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
        derivative: Option<usize>,
    },
    Integer {
        #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
        min: Option<i64>,
        #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
        max: Option<i64>,
        #[serde(rename = "@start")]
        start: i64,
    },
    Boolean {
        #[serde(rename = "@start")]
        start: bool,
    },
    Enumeration {
        #[serde(rename = "@declaredType")]
        declared_type: String,
        #[serde(rename = "@start")]
        start: i64,
    },
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Unknowns,
    #[serde(rename = "Derivatives", skip_serializing_if = "Unknowns::is_empty")]
    derivatives: Unknowns,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Unknowns::is_empty")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

impl Unknowns {
    fn is_empty(&self) -> bool {
        self.unknowns.is_empty()
    }
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
    #[serde(rename = "@dependenciesKind", skip_serializing_if = "Option::is_none")]
    dependencies_kind: Option<String>,
}

/// A real number as FMI reads it (xs:double): shortest text that round-trips.
fn num(v: f64) -> String {
    let s = format!("{v:?}");
    s.strip_suffix(".0").map(str::to_string).unwrap_or(s)
}

/// Exponents of kg, m, s, A, K, mol, cd, rad, and display units (name, factor).
type UnitSpec = ([i8; 8], Vec<(&'static str, f64)>);

/// SI decomposition and display units of every unit we use.
fn unit_table(name: &str) -> Option<UnitSpec> {
    let deg = 180.0 / std::f64::consts::PI;
    Some(match name {
        "s" => ([0, 0, 1, 0, 0, 0, 0, 0], vec![("ms", 1e3)]),
        "m" => ([0, 1, 0, 0, 0, 0, 0, 0], vec![("mm", 1e3)]),
        "kg" => ([1, 0, 0, 0, 0, 0, 0, 0], vec![]),
        "rad" => ([0, 0, 0, 0, 0, 0, 0, 1], vec![("deg", deg)]),
        "rad/s" => ([0, 0, -1, 0, 0, 0, 0, 1], vec![("deg/s", deg)]),
        "rad/s2" => ([0, 0, -2, 0, 0, 0, 0, 1], vec![("deg/s2", deg)]),
        "m/s" => ([0, 1, -1, 0, 0, 0, 0, 0], vec![]),
        "m/s2" => ([0, 1, -2, 0, 0, 0, 0, 0], vec![]),
        "N" => ([1, 1, -2, 0, 0, 0, 0, 0], vec![]),
        "N.m" => ([1, 2, -2, 0, 0, 0, 0, 0], vec![]),
        "N.m/s" => ([1, 2, -3, 0, 0, 0, 0, 0], vec![]),
        "N.m.s/rad" => ([1, 2, -1, 0, 0, 0, 0, -1], vec![]),
        "N.m/rad" => ([1, 2, -2, 0, 0, 0, 0, -1], vec![]),
        "N.m/(rad.s)" => ([1, 2, -3, 0, 0, 0, 0, -1], vec![]),
        "N.s/m" => ([1, 0, -1, 0, 0, 0, 0, 0], vec![]),
        "N/m" => ([1, 0, -2, 0, 0, 0, 0, 0], vec![]),
        "N.s/m2" => ([1, -1, -1, 0, 0, 0, 0, 0], vec![]),
        "N.m.s/rad2" => ([1, 2, -1, 0, 0, 0, 0, -2], vec![]),
        "kg.m2" => ([1, 2, 0, 0, 0, 0, 0, 0], vec![]),
        "J" => ([1, 2, -2, 0, 0, 0, 0, 0], vec![]),
        "W" => ([1, 2, -3, 0, 0, 0, 0, 0], vec![]),
        "Pa" => ([1, -1, -2, 0, 0, 0, 0, 0], vec![]),
        "Pa.s" => ([1, -1, -1, 0, 0, 0, 0, 0], vec![]),
        "kg/m3" => ([1, -3, 0, 0, 0, 0, 0, 0], vec![]),
        "m2" => ([0, 2, 0, 0, 0, 0, 0, 0], vec![]),
        "m4" => ([0, 4, 0, 0, 0, 0, 0, 0], vec![]),
        "Hz" => ([0, 0, -1, 0, 0, 0, 0, 0], vec![]),
        "1/s" => ([0, 0, -1, 0, 0, 0, 0, 0], vec![]),
        "1/s2" => ([0, 0, -2, 0, 0, 0, 0, 0], vec![]),
        "1" => ([0; 8], vec![]),
        _ => return None,
    })
}

/// The XML of an interface. `guid` and `date` are inserted as given (see [`guid_of`]).
pub fn render(iface: &Interface, guid: &str, date: &str) -> Result<String, String> {
    let mut unit_names: Vec<&str> = Vec::new();
    for v in &iface.variables {
        if let Kind::Real { unit: Some(u), .. } = v.kind {
            if !unit_names.contains(&u) {
                unit_names.push(u);
            }
        }
    }
    unit_names.sort_unstable();
    let mut units = Vec::new();
    for u in &unit_names {
        let (b, display) = unit_table(u)
            .ok_or_else(|| format!("unit '{u}' has no SI definition in unit_table"))?;
        let nz = |e: i8| (e != 0).then_some(e);
        units.push(UnitXml {
            name: u.to_string(),
            base: BaseUnit {
                kg: nz(b[0]),
                m: nz(b[1]),
                s: nz(b[2]),
                a: nz(b[3]),
                k: nz(b[4]),
                mol: nz(b[5]),
                cd: nz(b[6]),
                rad: nz(b[7]),
            },
            display: display
                .into_iter()
                .map(|(n, f)| DisplayUnit {
                    name: n.to_string(),
                    factor: num(f),
                })
                .collect(),
        });
    }
    for v in &iface.variables {
        if let Kind::Real {
            unit,
            display_unit: Some(d),
            ..
        } = v.kind
        {
            let known = unit
                .and_then(unit_table)
                .is_some_and(|(_, ds)| ds.iter().any(|(n, _)| *n == d));
            if !known {
                return Err(format!(
                    "{}: displayUnit '{d}' is not defined for its unit",
                    v.name
                ));
            }
        }
    }

    let variables = iface
        .variables
        .iter()
        .enumerate()
        .map(|(vr, v)| ScalarVariable {
            name: v.name.clone(),
            value_reference: vr,
            description: v.description.clone(),
            causality: match v.causality {
                Causality::Parameter => "parameter",
                Causality::CalculatedParameter => "calculatedParameter",
                Causality::Input => "input",
                Causality::Output => "output",
                Causality::Independent => "independent",
                Causality::Local => "local",
            },
            variability: match v.variability {
                Variability::Constant => "constant",
                Variability::Fixed => "fixed",
                Variability::Tunable => "tunable",
                Variability::Discrete => "discrete",
                Variability::Continuous => "continuous",
            },
            initial: v.initial.map(|i| match i {
                Initial::Exact => "exact",
                Initial::Approx => "approx",
                Initial::Calculated => "calculated",
            }),
            kind: match &v.kind {
                Kind::Real {
                    unit,
                    display_unit,
                    min,
                    max,
                    start,
                } => KindXml::Real {
                    unit: unit.map(str::to_string),
                    display_unit: display_unit.map(str::to_string),
                    min: min.map(num),
                    max: max.map(num),
                    start: start.map(num),
                    derivative: v.derivative_of.map(|vr| vr + 1),
                },
                Kind::Integer { min, max, start } => KindXml::Integer {
                    min: *min,
                    max: *max,
                    start: *start,
                },
                Kind::Boolean { start } => KindXml::Boolean { start: *start },
                Kind::Enumeration { type_index, start } => KindXml::Enumeration {
                    declared_type: iface.enumerations[*type_index].name.clone(),
                    start: *start,
                },
            },
        })
        .collect();

    // ModelStructure (FMI 2.0 §2.2.8): outputs and state derivatives in variable order with
    // the states and inputs they depend on directly, so that masters see which outputs close
    // algebraic loops and Model Exchange importers get the Jacobian's sparsity.
    let state_index = |i: usize| iface.state_variable(i).map(|vi| vi + 1);
    let input_index = |i: usize| iface.input_variable(i).map(|vi| vi + 1);
    let unknown = |vi: usize, v: &crate::cosim::interface::Variable| {
        let mut deps: Vec<usize> = match &v.state_deps {
            None => (0..iface.n_states).filter_map(state_index).collect(),
            Some(list) => list.iter().filter_map(|&i| state_index(i)).collect(),
        };
        if let Feedthrough::Inputs(list) = &v.feedthrough {
            deps.extend(list.iter().filter_map(|&i| input_index(i)));
        }
        deps.sort_unstable();
        deps.dedup();
        let kinds = vec!["dependent"; deps.len()];
        Unknown {
            index: vi + 1,
            dependencies: Some(
                deps.iter()
                    .map(|d| d.to_string())
                    .collect::<Vec<_>>()
                    .join(" "),
            ),
            dependencies_kind: (!kinds.is_empty()).then(|| kinds.join(" ")),
        }
    };
    let mut outputs = Vec::new();
    let mut derivatives = Vec::new();
    let mut initial = Vec::new();
    for (vi, v) in iface.variables.iter().enumerate() {
        match (v.causality, v.slot) {
            (Causality::Output, _) => outputs.push(unknown(vi, v)),
            (_, Slot::Derivative(_)) => derivatives.push(unknown(vi, v)),
            _ => {}
        }
        // Outputs, calculated parameters, states and derivatives are all computed at
        // initialisation from the parameters (and the inputs): no dependency list, i.e. all.
        let calculated = matches!(
            (v.causality, v.slot),
            (Causality::Output | Causality::CalculatedParameter, _)
                | (_, Slot::State(_) | Slot::Derivative(_))
        );
        if calculated {
            initial.push(Unknown {
                index: vi + 1,
                dependencies: None,
                dependencies_kind: None,
            });
        }
    }

    let de = iface.default_experiment;
    let fmd = Fmd {
        fmi_version: "2.0",
        model_name: &iface.model_name,
        guid,
        description: &iface.description,
        author: "robofmu",
        version: env!("CARGO_PKG_VERSION"),
        license: "MIT OR Apache-2.0",
        generation_tool: GENERATION_TOOL,
        generation_date_and_time: date,
        naming: "structured",
        event_indicators: 0,
        model_exchange: ModelExchange {
            model_identifier: &iface.model_identifier,
            needs_execution_tool: false,
            completed_step_not_needed: false,
            once_per_process: false,
            no_memory_management: true,
            get_set_state: true,
            serialize_state: true,
            directional_derivative: iface.provides_directional_derivative,
        },
        co_simulation: CoSimulation {
            model_identifier: &iface.model_identifier,
            needs_execution_tool: false,
            variable_step: true,
            interpolate_inputs: true,
            max_output_derivative_order: 1,
            asynchronous: false,
            once_per_process: false,
            no_memory_management: true,
            get_set_state: true,
            serialize_state: true,
            directional_derivative: iface.provides_directional_derivative,
        },
        units: UnitDefinitions { units },
        types: TypeDefinitions {
            types: iface
                .enumerations
                .iter()
                .map(|e| SimpleType {
                    name: e.name.clone(),
                    enumeration: EnumerationXml {
                        items: e
                            .items
                            .iter()
                            .enumerate()
                            .map(|(i, (n, d))| Item {
                                name: n.clone(),
                                value: i as i64 + 1,
                                description: d.clone(),
                            })
                            .collect(),
                    },
                })
                .collect(),
        },
        log_categories: LogCategories {
            categories: CATEGORIES
                .iter()
                .map(|(name, description)| Category { name, description })
                .collect(),
        },
        default_experiment: DefaultExperiment {
            start: num(de.start_time),
            stop: num(de.stop_time),
            tolerance: num(de.tolerance),
            step: num(de.step_size),
        },
        model_variables: ModelVariables { variables },
        model_structure: ModelStructure {
            outputs: Unknowns { unknowns: outputs },
            derivatives: Unknowns {
                unknowns: derivatives,
            },
            initial_unknowns: Unknowns { unknowns: initial },
        },
    };
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    fmd.serialize(ser)
        .map_err(|e| format!("XML serialisation failed: {e}"))?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}

/// GUID of an interface: a name-based UUID (RFC 4122 v5) of its XML with empty GUID and date,
/// so that any change of a variable, unit, start value or capability changes the GUID, and
/// nothing else does.
pub fn guid_of(iface: &Interface, identity: &[u8]) -> Result<String, String> {
    let canonical = render(iface, "", "")?;
    let ns = uuid::Uuid::NAMESPACE_URL;
    let mut bytes = format!("robofmu:{}", canonical).into_bytes();
    if !identity.is_empty() {
        // A generated FMU: its resource description is part of what the GUID names.
        bytes.extend_from_slice(b"\0resources:");
        bytes.extend_from_slice(identity);
    }
    let id = uuid::Uuid::new_v5(&ns, &bytes);
    Ok(format!("{{{id}}}"))
}

/// `generationDateAndTime` in the form FMI requires: `YYYY-MM-DDThh:mm:ssZ`.
pub fn date_time(t: std::time::SystemTime) -> String {
    humantime::format_rfc3339_seconds(t).to_string()
}
