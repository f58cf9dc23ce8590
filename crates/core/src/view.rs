//! What an environment shows of its current state, for videos: a native
//! task describes its scene in world coordinates ([`Scene`]) and the
//! toolkit's renderer (`aec-video`) draws it; an environment that renders
//! itself (MuJoCo through gymnasium's `render_mode="rgb_array"`) hands over
//! its pixels ([`Pixels`]).

/// One frame's worth of an environment's state.
#[derive(Clone, Debug, PartialEq)]
pub enum View {
    /// Shapes in world coordinates, for the renderer to draw.
    Scene(Scene),
    /// An image the environment rendered itself.
    Pixels(Pixels),
}

impl View {
    /// Frames per second of real time: one frame per environment step.
    pub fn fps(&self) -> f64 {
        match self {
            View::Scene(scene) => scene.fps,
            View::Pixels(pixels) => pixels.fps,
        }
    }
}

/// A 2-D scene: the window of the world to show, the task's fixed and
/// moving objects, and the agent.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The world window shown, `[x_min, x_max, y_min, y_max]`; the renderer
    /// keeps its aspect ratio.
    pub window: [f64; 4],
    /// Spacing of background grid lines in world units, or none: a task on
    /// an open plane (`point_run`) shows its motion against the grid.
    pub grid: Option<f64>,
    /// The objects, drawn in order.
    pub items: Vec<SceneItem>,
    /// The agent's position in the world.
    pub agent: [f64; 2],
    /// The agent's heading in radians from +x, counter-clockwise (for a
    /// point mass, the direction of its velocity).
    pub heading: f64,
    /// The agent's drawn radius in world units.
    pub agent_radius: f64,
    /// The step cost drawn in full red: the agent's colour goes from green
    /// at cost 0 to red at this cost.
    pub cost_scale: f64,
    /// Environment steps per second of simulated time.
    pub fps: f64,
}

/// A shape of a [`Scene`], in world coordinates.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneItem {
    /// A costly disc.
    Hazard {
        /// Its centre.
        centre: [f64; 2],
        /// Its radius.
        radius: f64,
    },
    /// The goal disc.
    Goal {
        /// Its centre.
        centre: [f64; 2],
        /// Its radius.
        radius: f64,
    },
    /// A path to follow, drawn as a circle outline.
    Track {
        /// Its centre.
        centre: [f64; 2],
        /// Its radius.
        radius: f64,
    },
    /// A wall or boundary, drawn as a thick segment.
    Wall {
        /// One end.
        from: [f64; 2],
        /// The other end.
        to: [f64; 2],
    },
}

/// An RGB image, `height` rows of `width` pixels of 3 bytes, top row first.
#[derive(Clone, Debug, PartialEq)]
pub struct Pixels {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `[height · width · 3]` bytes.
    pub rgb: Vec<u8>,
    /// Environment steps per second of simulated time.
    pub fps: f64,
}

impl Pixels {
    /// Checks that `rgb` holds `width · height · 3` bytes.
    pub fn check(&self) -> crate::Result<()> {
        let expected = self.width as usize * self.height as usize * 3;
        if self.width == 0 || self.height == 0 || self.rgb.len() != expected {
            return Err(crate::Error::Env(format!(
                "a rendered frame of {}×{} pixels holds {} bytes, not the {expected} of RGB",
                self.width,
                self.height,
                self.rgb.len()
            )));
        }
        Ok(())
    }
}
