//! The setters of the workspace's parameter builders, each written once
//! with its documentation: every builder takes its values one named,
//! documented method at a time, the same way.

/// Builder setters, inside an `impl` block: `name: Type => place;` makes
/// `pub fn name(mut self, value: Type) -> Self` that stores the value in
/// `self.place`, and `name: Type => Some(place);` one that stores
/// `Some(value)`. Each setter keeps the doc comment written above it.
///
/// ```
/// #[derive(Default)]
/// struct Params { steps: usize, limit: Option<f64> }
/// #[derive(Default)]
/// struct Builder { params: Params }
/// impl Builder {
///     plan_core::setters! {
///         /// Steps per run.
///         steps: usize => params.steps;
///         /// An optional limit.
///         limit: f64 => Some(params.limit);
///     }
/// }
/// let b = Builder::default().steps(3).limit(0.5);
/// assert_eq!((b.params.steps, b.params.limit), (3, Some(0.5)));
/// ```
#[macro_export]
macro_rules! setters {
    () => {};
    ($(#[$doc:meta])* $name:ident: $t:ty => Some($($place:tt).+); $($rest:tt)*) => {
        $(#[$doc])*
        pub fn $name(mut self, value: $t) -> Self {
            self.$($place).+ = Some(value);
            self
        }
        $crate::setters!($($rest)*);
    };
    ($(#[$doc:meta])* $name:ident: $t:ty => $($place:tt).+; $($rest:tt)*) => {
        $(#[$doc])*
        pub fn $name(mut self, value: $t) -> Self {
            self.$($place).+ = value;
            self
        }
        $crate::setters!($($rest)*);
    };
}
