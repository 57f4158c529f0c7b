//! Robotics, knowing nothing of FMI: rigid bodies and frames, serial chains from DH tables,
//! the parallel robots of the parallel-manipulator paper, flexible Timoshenko links on a mobile base (Korayem & Shafei), and
//! the robots of the papers built from them.

pub mod arms;
pub mod end_stop;
pub mod flexible;
pub mod gough_stewart;
pub mod kinematic_tree;
pub mod quattro;
pub mod rigid_body;
pub mod serial_chain;
pub mod spatial;
