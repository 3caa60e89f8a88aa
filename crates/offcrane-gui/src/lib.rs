//! offcrane's desktop front end: edit a scenario, run it on a worker
//! thread, keep several runs and compare them. Everything physical goes
//! through the `offcrane` library API; this crate only shows it.

pub mod app;
pub mod characteristic_view;
pub mod colours;
pub mod compensation_view;
pub mod crane_view;
pub mod design_view;
pub mod docs;
pub mod examples;
pub mod export;
pub mod filedialog;
pub mod forms;
pub mod jobs;
pub mod modes_view;
pub mod plots;
pub mod results_view;
pub mod runner;
pub mod runs;
pub mod screenshot;
pub mod sea_view;
pub mod studies;
pub mod sweep_view;
pub mod tab;
pub mod water;

pub use app::OffcraneApp;
