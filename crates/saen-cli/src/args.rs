//! Every command and flag of `saen`, in one place.

use std::net::SocketAddr;
use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// saen — program a multi-fingered hand with touch: States, Actions, Events.
#[derive(Debug, Parser)]
#[command(name = "saen", version, about, max_term_width = 100)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a task in the embedded simulator or, with --hardware, on a servo hand.
    Run(RunArgs),
    /// Show a robot: kinematic tree, DOFs, coupled joints, limits, locations.
    Model(ModelArgs),
    /// Pose and 6×n Jacobian of a point (base frame, linear rows first).
    Jacobian(JacobianArgs),
    /// Measure saen's hot paths (median ns per call).
    Bench(BenchArgs),
    /// One-shot analysis of an action: θ̇, E, rank and each point's share.
    Solve(SolveArgs),
    /// Validate a task file (and its scenario), a scenario, a hand
    /// description, a URDF or touch settings, or every such file in a folder,
    /// without running anything (exit 1 on errors).
    Check(CheckArgs),
    /// Draw a task's State network (DOT, Mermaid or SVG).
    Graph(GraphArgs),
    /// The touch sensor: taxel layout, pictures, readouts of a frame.
    Touch(TouchArgs),
    /// Plot a run record (.mcap): State timeline, forces, E, joints, hand postures (PNG + SVG).
    Plot(PlotArgs),
    /// Emulate a hardware file's Dynamixel servos on a pseudo-terminal, with faults.
    Emulate(EmulateArgs),
    /// Run N randomized variants of a task's scenario in parallel and judge
    /// each by the scenario's outcomes: success rate, interval, worst variant.
    Sweep(SweepArgs),
    /// Stream a run record (.mcap) to Foxglove live, at its recorded pace.
    Replay(ReplayArgs),
}

/// `saen sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The task file (TOML).
    pub task: PathBuf,
    /// Scenario file (default: the task's `scenario`).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Number of variants (indices 0 to N−1).
    #[arg(long)]
    pub variants: u64,
    /// Seed the variants are drawn from.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Worker threads (default: the available cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Simulated time per variant (s).
    #[arg(long, default_value_t = 40.0)]
    pub until: f64,
    /// Write the results as JSON here.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No line per finished variant while running.
    #[arg(long, short)]
    pub quiet: bool,
}

/// `saen replay`.
#[derive(Debug, Args)]
pub struct ReplayArgs {
    /// The run record (MCAP) written by `saen run --record`.
    pub record: PathBuf,
    /// Serve on this address (Foxglove WebSocket; port 0 picks a free port).
    #[arg(long, value_name = "ADDR", default_value = "127.0.0.1:8765")]
    pub live: SocketAddr,
    /// Simulated seconds per wall second (2: twice as fast).
    #[arg(long, default_value_t = 1.0)]
    pub speed: f64,
    /// Wait this long (s) for a client to subscribe before starting; 0 starts at once.
    #[arg(long, default_value_t = 600.0)]
    pub wait: f64,
}

/// `saen plot`.
#[derive(Debug, Args)]
pub struct PlotArgs {
    /// The run record (MCAP) written by `saen run --record`.
    pub record: PathBuf,
    /// Directory for the images (created if missing).
    #[arg(long, default_value = "plots")]
    pub out: PathBuf,
}

/// `saen check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The file (its kind is recognised) or a folder (every `.toml` and
    /// `.urdf` file in it).
    pub task: PathBuf,
}

/// `saen graph`.
#[derive(Debug, Args)]
pub struct GraphArgs {
    /// The task file (TOML).
    pub task: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value_t = GraphFormatArg::Dot)]
    pub format: GraphFormatArg,
    /// Write to this file instead of standard output.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Graph formats.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum GraphFormatArg {
    /// Graphviz DOT.
    Dot,
    /// Mermaid flowchart.
    Mermaid,
    /// SVG (saen's own layout).
    Svg,
}

/// `saen run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The task file (TOML).
    pub task: PathBuf,
    /// Scenario file (default: the task's `scenario`, else the robot alone).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Write a run record (MCAP) here.
    #[arg(long)]
    pub record: Option<PathBuf>,
    /// Write plots of the run to this directory (needs no --record: a
    /// temporary record is used).
    #[arg(long)]
    pub plots: Option<PathBuf>,
    /// Stop after this much simulated time (s).
    #[arg(long, default_value_t = 40.0)]
    pub until: f64,
    /// Pace the run to wall-clock time (default: as fast as possible).
    #[arg(long)]
    pub realtime: bool,
    /// Run variant K of the scenario's `[sweep]` (as `saen sweep` ran it).
    #[arg(long, value_name = "K")]
    pub variant: Option<u64>,
    /// The seed of `--variant` (as given to `saen sweep`).
    #[arg(long, default_value_t = 0, requires = "variant")]
    pub seed: u64,
    /// Serve the run live to Foxglove (WebSocket) on ADDR; without ADDR on 127.0.0.1:8765
    /// (loopback only). Port 0 picks a free port (printed on stderr).
    #[arg(long, value_name = "ADDR", num_args = 0..=1, default_missing_value = "127.0.0.1:8765")]
    pub live: Option<SocketAddr>,
    /// No progress line.
    #[arg(long, short)]
    pub quiet: bool,
    /// Run on a Dynamixel servo hand described by this hardware file (TOML, see
    /// docs/hardware.md) instead of the simulator.
    #[arg(long, value_name = "HARDWARE.toml", conflicts_with_all = ["scenario", "realtime"])]
    pub hardware: Option<PathBuf>,
    /// Serial port of the servo bus (overrides the hardware file's; may be an emulator's
    /// link).
    #[arg(long, requires = "hardware")]
    pub port: Option<PathBuf>,
    /// Run the hardware cycle's thread under SCHED_FIFO at this priority (1–99); an error
    /// where not permitted.
    #[arg(long, requires = "hardware", value_name = "1-99")]
    pub rt_priority: Option<u8>,
    /// Lock the process's memory (mlockall) before the hardware cycle starts; an error
    /// where not permitted.
    #[arg(long, requires = "hardware")]
    pub lock_memory: bool,
}

/// `saen emulate`.
#[derive(Debug, Args)]
pub struct EmulateArgs {
    /// The hardware file whose servos to emulate.
    pub hardware: PathBuf,
    /// Where to link the pseudo-terminal (pass it to `saen run --port`).
    #[arg(long)]
    pub link: PathBuf,
    /// A servo stops answering: ID (never answers) or ID@SECONDS after the run start
    /// (repeatable).
    #[arg(long, value_name = "ID[@S]")]
    pub drop: Vec<String>,
    /// A servo raises a hardware error (overload) at ID@SECONDS after the run start
    /// (repeatable).
    #[arg(long, value_name = "ID@S")]
    pub alert: Vec<String>,
    /// Fraction of status packets sent with a corrupted CRC (from --faults-from on).
    #[arg(long, default_value_t = 0.0, value_name = "RATE")]
    pub crc_error_rate: f64,
    /// Send every status packet this late (ms; from --faults-from on).
    #[arg(long, default_value_t = 0.0, value_name = "MS")]
    pub late_ms: f64,
    /// When CRC corruption and lateness begin (s after the run start: the first torque on).
    #[arg(long, default_value_t = 0.0, value_name = "S")]
    pub faults_from: f64,
    /// Close the pseudo-terminal this long after the run start (s).
    #[arg(long, value_name = "S")]
    pub vanish_after: Option<f64>,
    /// Seed of the CRC corruption's random numbers.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Emulate a touch skin pressed at LOCATION=NEWTONS (repeatable): taxel frames over UDP.
    #[arg(long, value_name = "LOCATION=N", conflicts_with = "skin_frame")]
    pub skin_press: Vec<String>,
    /// Emulate a touch skin sending this frame file (JSON, `saen touch --write-frame`).
    #[arg(long, value_name = "FILE")]
    pub skin_frame: Option<PathBuf>,
    /// Where the skin frames go (default: the hardware file's `[skin] udp`).
    #[arg(long, value_name = "IP:PORT", conflicts_with = "skin_serial")]
    pub skin_to: Option<String>,
    /// Send the skin frames down a pseudo-terminal linked at this path instead (a serial
    /// skin; the hardware file's `[skin] serial` names the same path).
    #[arg(long, value_name = "LINK")]
    pub skin_serial: Option<PathBuf>,
    /// On a serial skin, also send garbage between frames and cut some frames short.
    #[arg(long, requires = "skin_serial")]
    pub skin_noise: bool,
    /// The skin stops sending this long after the run start (s).
    #[arg(long, value_name = "S")]
    pub skin_stop_after: Option<f64>,
}

/// `saen model`.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// A shipped robot name (right-hand, left-hand-arm, dual-arm, leap-hand) or a
    /// path to a .urdf or .hand.toml.
    pub robot: String,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `saen jacobian`.
#[derive(Debug, Args)]
pub struct JacobianArgs {
    /// A shipped robot name or a path to a .urdf or .hand.toml.
    pub robot: String,
    /// Joint positions, comma-separated, DOF order (rad or m); default all 0.
    #[arg(long, value_name = "Q1,Q2,...", allow_hyphen_values = true)]
    pub q: Option<String>,
    /// A named location (see `saen model`).
    #[arg(long, conflicts_with_all = ["link", "point"], required_unless_present = "link")]
    pub at: Option<String>,
    /// A link name (with --point).
    #[arg(long, requires = "point")]
    pub link: Option<String>,
    /// A point in the link frame, x,y,z (m).
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        requires = "link"
    )]
    pub point: Option<String>,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `saen solve`.
#[derive(Debug, Args)]
pub struct SolveArgs {
    /// A shipped robot name or a path to a .urdf or .hand.toml.
    pub robot: String,
    /// The request: JSON with `q`, `measured_force`, `points`, `options`.
    #[arg(long, value_name = "FILE.json")]
    pub request: PathBuf,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `saen bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Which hot path.
    pub what: BenchTarget,
    /// Number of points (control points / Jacobians); repeat for several.
    #[arg(long, value_delimiter = ',', default_values_t = [1usize, 10, 50])]
    pub points: Vec<usize>,
    /// Robot to run on.
    #[arg(long, default_value = "left-hand-arm")]
    pub robot: String,
    /// Timed samples per point count (each a batch of calls).
    #[arg(long, default_value_t = 200)]
    pub samples: usize,
    /// `control` only: also time a textbook cycle (dense stacked J, eq. 12
    /// by nalgebra's SVD pseudo-inverse) on the same inputs, in batches
    /// alternating with saen's, and print both and their ratio.
    #[arg(long)]
    pub baseline: bool,
    /// `control` only: also time each stage of the cycle alone, with its
    /// floating-point operation count.
    #[arg(long)]
    pub stages: bool,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// Also write the JSON to this file.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Benchmarkable hot paths.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum BenchTarget {
    /// FK plus N stacked point Jacobians.
    Kinematics,
    /// One touch scan into every readout of the robot's hand (`--points`
    /// is not used).
    Touch,
    /// The full control cycle: FK, N points, the exact solve, limits, E.
    Control,
}

/// `saen touch`.
#[derive(Debug, Args)]
pub struct TouchArgs {
    /// A shipped robot name or a path to a .urdf or .hand.toml.
    pub robot: String,
    /// Draw the taxel layout on an unfolded hand (like the seed's Fig. 2) to
    /// this file: `.svg` or `.png`.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// A frame file (JSON; see docs/touch.md) to read out and, with --out,
    /// draw as a heat map.
    #[arg(long, conflicts_with = "press")]
    pub frame: Option<PathBuf>,
    /// Press a location with a force through the simulated skin,
    /// LOCATION=NEWTONS (repeatable); makes the frame.
    #[arg(long, value_name = "LOCATION=N")]
    pub press: Vec<String>,
    /// Touch settings (TOML, `[sensor]` and `[readout]`) for --press and the
    /// readouts; default: an ideal sensor with 2.5 mm skin spread.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Write the frame (from --press or --frame) to this JSON file.
    #[arg(long)]
    pub write_frame: Option<PathBuf>,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}
