//! What an environment looks like at a moment: a few shapes in world
//! units, y up, for a renderer to draw (`ene play`). Each task draws
//! itself from its own state, so no renderer needs to know any task.

/// A colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

/// One shape of a [`Scene`], in world units.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A filled polygon (its points in order around it).
    Polygon {
        /// Corners.
        points: Vec<(f64, f64)>,
        /// Fill.
        colour: Rgb,
    },
    /// A segment of a width, with round ends: a rod, a limb, a capsule
    /// seen from the side.
    Segment {
        /// One end.
        from: (f64, f64),
        /// The other end.
        to: (f64, f64),
        /// Its width.
        width: f64,
        /// Fill.
        colour: Rgb,
    },
    /// A filled circle.
    Circle {
        /// Centre.
        centre: (f64, f64),
        /// Radius.
        radius: f64,
        /// Fill.
        colour: Rgb,
    },
}

/// A picture of an environment: the region of the world shown (`x` and
/// `y` ranges) and the shapes in it, drawn in order on `background`.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The x range shown.
    pub x: (f64, f64),
    /// The y range shown.
    pub y: (f64, f64),
    /// The colour behind everything.
    pub background: Rgb,
    /// The shapes, back to front.
    pub shapes: Vec<Shape>,
}

impl Scene {
    /// An empty scene of the region `x` × `y` on white.
    pub fn new(x: (f64, f64), y: (f64, f64)) -> Self {
        Self {
            x,
            y,
            background: Rgb(255, 255, 255),
            shapes: Vec::new(),
        }
    }

    /// Adds a rectangle of `width` × `height` centred on `centre`, turned
    /// by `angle` radians (counter-clockwise).
    pub fn rectangle(
        &mut self,
        centre: (f64, f64),
        (width, height): (f64, f64),
        angle: f64,
        colour: Rgb,
    ) {
        let (s, c) = angle.sin_cos();
        let (hw, hh) = (width / 2.0, height / 2.0);
        let points = [(-hw, -hh), (hw, -hh), (hw, hh), (-hw, hh)]
            .map(|(x, y)| (centre.0 + c * x - s * y, centre.1 + s * x + c * y))
            .to_vec();
        self.shapes.push(Shape::Polygon { points, colour });
    }
}
