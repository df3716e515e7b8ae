//! [`LocationTable`]: the hand locations a task uses, resolved once to
//! indices so that the control cycle never looks names up.

use std::collections::HashMap;

use nalgebra::{Point3, Unit, Vector3};
use saen_model::{BodyPoint, Location, Robot};

use crate::TaskError;

/// Index of a location in a task's [`LocationTable`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LocationIx(pub(crate) usize);

impl LocationIx {
    /// Position in the table.
    pub fn index(self) -> usize {
        self.0
    }
}

/// One location used by a task: a named hand location or a bare link point.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskLocation {
    /// The name (`index.tip`, or `link:<link>@x,y,z` for a bare point).
    pub name: String,
    /// The point on its link.
    pub point: BodyPoint,
    /// Outward normal in the link frame (bare points: the link's +z).
    pub normal: Unit<Vector3<f64>>,
}

/// The locations a task refers to, in first-use order.
#[derive(Debug, Clone, Default)]
pub struct LocationTable {
    items: Vec<TaskLocation>,
    by_name: HashMap<String, LocationIx>,
}

impl LocationTable {
    /// Adds (or finds) a named hand location of `robot`.
    pub fn named(&mut self, robot: &Robot, name: &str) -> Result<LocationIx, TaskError> {
        if let Some(&ix) = self.by_name.get(name) {
            return Ok(ix);
        }
        let loc: &Location = robot
            .hand
            .find(name)
            .map_err(|_| TaskError::UnknownLocation {
                name: name.to_string(),
                suggestion: robot.hand.suggest(name).map(str::to_string),
            })?;
        Ok(self.push(TaskLocation {
            name: name.to_string(),
            point: loc.body_point(),
            normal: loc.normal,
        }))
    }

    /// Adds (or finds) a point on a link given in the link frame.
    pub fn link_point(
        &mut self,
        robot: &Robot,
        link: &str,
        point: Point3<f64>,
    ) -> Result<LocationIx, TaskError> {
        let id = robot
            .model
            .link_id(link)
            .ok_or_else(|| TaskError::UnknownLink {
                name: link.to_string(),
                suggestion: saen_config::did_you_mean(
                    link,
                    robot.model.links().iter().map(|l| l.name.as_str()),
                )
                .map(str::to_string),
            })?;
        let name = format!("link:{link}@{},{},{}", point.x, point.y, point.z);
        if let Some(&ix) = self.by_name.get(&name) {
            return Ok(ix);
        }
        Ok(self.push(TaskLocation {
            name,
            point: BodyPoint::new(id, point),
            normal: Vector3::z_axis(),
        }))
    }

    fn push(&mut self, loc: TaskLocation) -> LocationIx {
        let ix = LocationIx(self.items.len());
        self.by_name.insert(loc.name.clone(), ix);
        self.items.push(loc);
        ix
    }

    /// All locations, by index.
    pub fn items(&self) -> &[TaskLocation] {
        &self.items
    }

    /// A location by index.
    pub fn get(&self, ix: LocationIx) -> &TaskLocation {
        &self.items[ix.0]
    }

    /// A location's index by name, if the task uses it.
    pub fn find(&self, name: &str) -> Option<LocationIx> {
        self.by_name.get(name).copied()
    }

    /// Number of locations.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Whether the task uses no location.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
}
