//! The table macro both FMI layers build their state machine with: one line per function
//! (name, interface, the states it may be called in), from which the function enum, its
//! list, the C names, the interfaces and the masks are generated.

/// `function_table!("fmi2"; DoStep: CoSimulation = mask; ...)` defines `Func` in the
/// calling module, whose `Scope` enum names the interfaces.
macro_rules! function_table {
    ($prefix:literal; $($f:ident: $scope:ident = $mask:expr;)*) => {
        /// Every function of this FMI version that takes an instance.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Func {
            $($f,)*
        }

        impl Func {
            /// Every function, in the table's order.
            pub const ALL: &'static [Func] = &[$(Func::$f,)*];

            /// The states the function may be called in, a mask of `State` bits.
            pub const fn allowed(self) -> u32 {
                match self {
                    $(Func::$f => $mask,)*
                }
            }

            /// The interface the function belongs to.
            pub const fn scope(self) -> Scope {
                match self {
                    $(Func::$f => Scope::$scope,)*
                }
            }

            /// The C name, for messages.
            pub const fn name(self) -> &'static str {
                match self {
                    $(Func::$f => concat!($prefix, stringify!($f)),)*
                }
            }
        }
    };
}

/// The mask of some states: `mask![Instantiated, EventMode]`.
macro_rules! mask {
    ($($s:ident),* $(,)?) => {
        0 $(| $s as u32)*
    };
}

pub(crate) use {function_table, mask};
