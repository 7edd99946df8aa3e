//! The pieces both export macros ([`export_fmi2!`](crate::export_fmi2),
//! [`export_fmi3!`](crate::export_fmi3)) are made of. Each version lists its functions once,
//! with their C signatures, in a table macro (`__fmi2_functions!`, `__fmi3_functions!`),
//! which hands the list to a macro given to it:
//! - [`__fmi_fns!`](crate::__fmi_fns) makes one C wrapper per function, which forwards its
//!   arguments to the generic function of the same name in the version's `abi` module, or
//!   refuses the call;
//! - [`__fmi_args!`](crate::__fmi_args) makes the argument types the generic functions take,
//!   so that they spell no C signature of their own and the compiler ties them to the list.
//!
//! A table entry is `group Func => cName(arg: Type, ...) -> Ret;`, where the group says who
//! provides the function: `platform` (no instance), `common` (every model), `cs` or `me`
//! (a model with that interface), or `none` (refused: what the layer does not provide).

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

/// What [`export_fmi2!`](crate::export_fmi2) and [`export_fmi3!`](crate::export_fmi3) expand
/// to, for version `$v` with table `$table`: the wrappers live in module `$module`, which
/// imports the table's C type names `$types` from the version's `abi` and sees the model as
/// `super::$alias`; they are re-exported from where the macro is invoked. `in_process` gives
/// them without C names; the interfaces named are checked against the model's XML.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_export {
    ($v:ident $table:ident $alias:ident $module:ident $types:tt in_process $M:ty: $($i:ident),+) => {
        $crate::__fmi_export!(@ [inline] $v $table $alias $module $types $M: $($i),+);
    };
    ($v:ident $table:ident $alias:ident $module:ident $types:tt $M:ty: $($i:ident),+) => {
        $crate::__fmi_export!(@ [no_mangle] $v $table $alias $module $types $M: $($i),+);
    };
    (@ [$a:meta] $v:ident $table:ident $alias:ident $module:ident $types:tt $M:ty: CoSimulation, ModelExchange) => {
        $crate::__fmi_export!(@@ [$a] $v $table $alias $module $types $M, cs, me);
    };
    (@ [$a:meta] $v:ident $table:ident $alias:ident $module:ident $types:tt $M:ty: CoSimulation) => {
        $crate::__fmi_export!(@@ [$a] $v $table $alias $module $types $M, cs, no_me);
    };
    (@ [$a:meta] $v:ident $table:ident $alias:ident $module:ident $types:tt $M:ty: ModelExchange) => {
        $crate::__fmi_export!(@@ [$a] $v $table $alias $module $types $M, no_cs, me);
    };
    (@@ [$a:meta] $v:ident $table:ident $alias:ident $module:ident {$($types:ident),*} $M:ty, $cs:ident, $me:ident) => {
        #[doc(hidden)]
        #[allow(non_camel_case_types)]
        type $alias = $M;
        #[allow(unused_imports)]
        pub use $module::*;
        #[doc(hidden)]
        mod $module {
            #[allow(unused_imports)]
            use $crate::$v::abi::{$($types),*};
            #[allow(unused_imports)]
            use ::std::ffi::{c_char, c_int, c_void};
            type M = super::$alias;
            const _: () = $crate::fmi::vars::check(<M as $crate::fmi::model::Model>::DESCRIPTION);
            const _: () = assert!(
                <M as $crate::fmi::model::Model>::DESCRIPTION.co_simulation == $crate::__fmi_flag!($cs)
                    && <M as $crate::fmi::model::Model>::DESCRIPTION.model_exchange == $crate::__fmi_flag!($me),
                "the interfaces given to the export macro differ from those modelDescription.xml declares"
            );
            $crate::$table!(__fmi_fns!($v [$a] M, $cs, $me;));
        }
    };
}

/// The C wrappers of FMI version `$v` (`fmi2`, `fmi3`) for model `$M` with interfaces `$cs`,
/// `$me`, from the version's table (see the module documentation).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_fns {
    ($v:ident [$a:meta] $M:ty, $cs:ident, $me:ident;
     $($group:ident $func:ident => $name:ident($($arg:ident: $ty:ty),*) -> $ret:ty;)*) => {
        $(
            #[$a]
            #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
            #[allow(clippy::too_many_arguments, unused_variables, unused_unsafe)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
                // SAFETY: the host's arguments, passed on unchanged; the contract is the
                // standard's.
                unsafe { $crate::__fmi_body!($v $group $cs $me $M; $func, $name($($arg),*)) }
            }
        )*
    };
}

/// The body of one wrapper: forward, or refuse (see [`__fmi_fns!`](crate::__fmi_fns)).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_body {
    ($v:ident platform $cs:ident $me:ident $M:ty; $func:ident, $name:ident()) => {
        $crate::$v::abi::$name()
    };
    ($v:ident common $cs:ident $me:ident $M:ty; $func:ident, $name:ident($($arg:ident),*)) => {
        $crate::$v::abi::$name::<$M>(($($arg,)*))
    };
    ($v:ident cs cs $me:ident $M:ty; $func:ident, $name:ident($($arg:ident),*)) => {
        $crate::$v::abi::$name::<$M>(($($arg,)*))
    };
    ($v:ident me $cs:ident me $M:ty; $func:ident, $name:ident($($arg:ident),*)) => {
        $crate::$v::abi::$name::<$M>(($($arg,)*))
    };
    ($v:ident cs no_cs $me:ident $M:ty; $func:ident, $name:ident($first:ident $(, $arg:ident)*)) => {
        $crate::$v::abi::refused::<$M>($first, $crate::$v::state::Func::$func)
    };
    ($v:ident me $cs:ident no_me $M:ty; $func:ident, $name:ident($first:ident $(, $arg:ident)*)) => {
        $crate::$v::abi::refused::<$M>($first, $crate::$v::state::Func::$func)
    };
    ($v:ident none $cs:ident $me:ident $M:ty; $func:ident, $name:ident($first:ident $(, $arg:ident)*)) => {
        $crate::$v::abi::refused::<$M>($first, $crate::$v::state::Func::$func)
    };
}

/// The argument types of the generic functions: for each C function `cName` of a table,
/// `args::cName` is the tuple of its parameter types (see the module documentation).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_args {
    ($($group:ident $func:ident => $name:ident($($arg:ident: $ty:ty),*) -> $ret:ty;)*) => {
        $(
            #[allow(non_camel_case_types)]
            #[doc = concat!("The parameter types of ", stringify!($name), ".")]
            pub type $name = ($($ty,)*);
        )*
    };
}
