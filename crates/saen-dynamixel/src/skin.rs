//! [`Skin`]: the touch source a hardware file's `[skin]` names — taxel frames over UDP
//! ([`UdpSkin`]) or a serial port ([`SerialSkin`]), the same frames either way.

use saen_touch::{Scan, SkinStats, TouchSource, UdpSkin};

use crate::config::{SkinConfig, SkinLink};
use crate::{HardwareError, SerialSkin};

/// A real skin on one of its links.
#[derive(Debug)]
pub enum Skin {
    /// Frames as UDP datagrams.
    Udp(UdpSkin),
    /// Frames down a serial line.
    Serial(SerialSkin),
}

impl Skin {
    /// Opens the skin of `config` for a layout of `taxels` taxels.
    pub fn open(config: &SkinConfig, taxels: usize) -> Result<Self, HardwareError> {
        let period = config.scan_period_s;
        Ok(match &config.link {
            SkinLink::Udp(addr) => Skin::Udp(
                UdpSkin::bind(*addr, taxels, period)
                    .map_err(|source| HardwareError::Skin { source })?,
            ),
            SkinLink::Serial { path, baud } => {
                Skin::Serial(SerialSkin::open(path, *baud, taxels, period)?)
            }
        })
    }

    /// What the skin delivered so far.
    pub fn stats(&self) -> SkinStats {
        match self {
            Skin::Udp(s) => s.stats(),
            Skin::Serial(s) => s.stats(),
        }
    }
}

impl TouchSource for Skin {
    fn taxel_count(&self) -> usize {
        match self {
            Skin::Udp(s) => s.taxel_count(),
            Skin::Serial(s) => s.taxel_count(),
        }
    }

    fn latest(&mut self, now: f64) -> Option<Scan<'_>> {
        match self {
            Skin::Udp(s) => s.latest(now),
            Skin::Serial(s) => s.latest(now),
        }
    }
}
