//! Co-simulation: the variables of a unit, the model contract, ODE solvers, and the generic
//! driver that advances a model over communication steps. Knows nothing of the C ABI.

pub mod entry;
pub mod implicit;
pub mod integrator;
pub mod interface;
mod iteration_matrix;
mod lagged_correction;
pub mod model;
pub mod param_table;
pub mod rosenbrock;
pub mod scene;
pub mod solver;
pub mod unit;

pub use entry::ModelEntry;
pub use interface::{Interface, InterfaceBuilder, Parameters};
pub use model::{Model, Sketch, Stateless, StatelessModel};
pub use scene::{Part, Scene, Shape};
pub use unit::{Described, Driven, StepOutcome, Unit, UnitState, PROJECTION_EVENT_TOLERANCE};
