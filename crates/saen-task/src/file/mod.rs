//! Task files: TOML descriptions of a task (see `docs/task-files.md`),
//! loaded through the same [`TaskBuilder`](crate::TaskBuilder) as Rust
//! tasks, with every problem reported at once with `file:line:col`.

mod check;
mod events;
mod index;
mod load;
mod points;
mod sanity;

pub use load::{LoadedTask, PERIOD_RANGE, load_task, load_task_str};
