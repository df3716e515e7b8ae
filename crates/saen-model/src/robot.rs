//! [`Robot`]: a model with its hand description, loaded by name or path.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::hand::HandDescription;
use crate::{Location, Model, ModelError, shipped, urdf};
use saen_config::{Source, did_you_mean};

/// Where a robot was loaded from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RobotOrigin {
    /// A robot shipped with saen, by name.
    Shipped(&'static str),
    /// Files on disk.
    Files {
        /// The URDF.
        urdf: PathBuf,
        /// The hand description, if there is one.
        hand: Option<PathBuf>,
    },
}

/// A robot model plus its hand description.
#[derive(Debug, Clone)]
pub struct Robot {
    /// Kinematic tree.
    pub model: Arc<Model>,
    /// Named hand-surface locations (empty for a bare URDF).
    pub hand: HandDescription,
    /// Where it came from.
    pub origin: RobotOrigin,
}

fn read(path: &Path) -> Result<String, ModelError> {
    saen_config::read_text(path).map_err(|source| ModelError::Io {
        path: path.to_path_buf(),
        source,
    })
}

fn hand_path_beside(urdf: &Path) -> Option<PathBuf> {
    let stem = urdf.file_stem()?.to_str()?;
    let p = urdf.with_file_name(format!("{stem}.hand.toml"));
    p.is_file().then_some(p)
}

impl Robot {
    /// Loads a robot from a path (a `.urdf`, or a `.toml` hand description
    /// naming its URDF) or, if no such file exists, a shipped robot by name.
    pub fn load(name_or_path: &str) -> Result<Robot, ModelError> {
        let path = Path::new(name_or_path);
        if path.is_file() {
            return Self::from_path(path);
        }
        if let Some(s) = shipped::find(name_or_path) {
            return Self::shipped(s);
        }
        let looks_like_path = name_or_path.contains('/')
            || name_or_path.ends_with(".urdf")
            || name_or_path.ends_with(".toml");
        if looks_like_path {
            return Err(ModelError::Io {
                path: path.to_path_buf(),
                source: std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"),
            });
        }
        let known = shipped::names();
        Err(ModelError::UnknownRobot {
            name: name_or_path.to_string(),
            suggestion: did_you_mean(name_or_path, known.iter().copied()).map(str::to_string),
            known: known.iter().map(|s| s.to_string()).collect(),
        })
    }

    fn shipped(s: &'static shipped::ShippedRobot) -> Result<Robot, ModelError> {
        let model = urdf::model_from_urdf_str(s.urdf, &format!("{}.urdf", s.name))?;
        let hand = HandDescription::from_toml(
            &Source::new(format!("{}.hand.toml", s.name), s.hand),
            &model,
        )
        .map_err(|diagnostics| ModelError::Config { diagnostics })?;
        Ok(Robot {
            model: Arc::new(model),
            hand,
            origin: RobotOrigin::Shipped(s.name),
        })
    }

    /// Loads from files: a `.toml` hand description (its `urdf` key is
    /// relative to it) or a `.urdf` (with `<stem>.hand.toml` beside it if
    /// present).
    pub fn from_path(path: &Path) -> Result<Robot, ModelError> {
        let (urdf_path, hand_path) = if path.extension().is_some_and(|e| e == "toml") {
            let text = read(path)?;
            let source = Source::new(path.display().to_string(), text);
            let Some(rel) = crate::hand::urdf_key(&source) else {
                return Err(ModelError::Config {
                    diagnostics: Box::new(saen_config::Diagnostics {
                        source,
                        items: vec![saen_config::Diagnostic::error(
                            "a hand description needs `urdf = \"<file>.urdf\"` to name its robot",
                            Some(0..0),
                        )],
                    }),
                });
            };
            let base = path.parent().unwrap_or(Path::new("."));
            (base.join(rel), Some(path.to_path_buf()))
        } else {
            (path.to_path_buf(), hand_path_beside(path))
        };
        let text = read(&urdf_path)?;
        let model = urdf::model_from_urdf_str(&text, &urdf_path.display().to_string())?;
        let hand = match &hand_path {
            Some(h) => {
                let source = Source::new(h.display().to_string(), read(h)?);
                HandDescription::from_toml(&source, &model)
                    .map_err(|diagnostics| ModelError::Config { diagnostics })?
            }
            None => HandDescription::default(),
        };
        Ok(Robot {
            model: Arc::new(model),
            hand,
            origin: RobotOrigin::Files {
                urdf: urdf_path,
                hand: hand_path,
            },
        })
    }

    /// A robot from a URDF string (no hand description).
    pub fn from_urdf_str(text: &str, file: &str) -> Result<Robot, ModelError> {
        Ok(Robot {
            model: Arc::new(urdf::model_from_urdf_str(text, file)?),
            hand: HandDescription::default(),
            origin: RobotOrigin::Files {
                urdf: PathBuf::from(file),
                hand: None,
            },
        })
    }

    /// A location by name, with "did you mean" on a miss.
    pub fn location(&self, name: &str) -> Result<&Location, ModelError> {
        self.hand.find(name)
    }

    /// The robot's name (from the URDF).
    pub fn name(&self) -> &str {
        self.model.name()
    }
}
