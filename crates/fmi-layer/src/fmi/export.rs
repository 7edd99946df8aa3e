//! The pieces both export macros ([`export_fmi2!`](crate::export_fmi2),
//! [`export_fmi3!`](crate::export_fmi3)) are made of: one wrapper per C function, which
//! forwards its arguments to the generic function of the same name in the version's `abi`
//! module, or refuses the call.

/// Whether an interface is named (`cs`, `me`) or not (`no_cs`, `no_me`).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_flag {
    (cs) => {
        true
    };
    (me) => {
        true
    };
    (no_cs) => {
        false
    };
    (no_me) => {
        false
    };
}

/// Wrappers of one group of functions of FMI version `$v` (`fmi2`, `fmi3`): each forwards
/// to the generic function of its name (`yes`, `cs`, `me`), or, for an interface the model
/// lacks (`no_cs`, `no_me`) or what the layer does not provide (`no`), refuses the call
/// with the version's error status.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_fns {
    ($v:ident $mode:ident [$a:meta] $M:ty; $($func:ident => $name:ident($first:ident: $t0:ty $(, $arg:ident: $ty:ty)*) -> $ret:ty;)*) => {
        $(
            #[$a]
            #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments, unused_variables)]
            pub unsafe extern "C" fn $name($first: $t0 $(, $arg: $ty)*) -> $ret {
                // SAFETY: the host's arguments, passed on unchanged; the contract is the
                // standard's.
                unsafe { $crate::__fmi_body!($v $mode $M, $func, $name($first $(, $arg)*)) }
            }
        )*
    };
}

/// The body of one wrapper: forward, or refuse (see [`__fmi_fns!`](crate::__fmi_fns)).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_body {
    ($v:ident no_cs $M:ty, $func:ident, $name:ident($first:ident $(, $arg:ident)*)) => {
        $crate::$v::abi::refused::<$M>($first, $crate::$v::state::Func::$func)
    };
    ($v:ident no_me $M:ty, $func:ident, $name:ident($first:ident $(, $arg:ident)*)) => {
        $crate::$v::abi::refused::<$M>($first, $crate::$v::state::Func::$func)
    };
    ($v:ident no $M:ty, $func:ident, $name:ident($first:ident $(, $arg:ident)*)) => {
        $crate::$v::abi::refused::<$M>($first, $crate::$v::state::Func::$func)
    };
    ($v:ident $mode:ident $M:ty, $func:ident, $name:ident($($arg:ident),*)) => {
        $crate::$v::abi::$name::<$M>($($arg),*)
    };
}
