//! `fmi3Get<T>` and `fmi3Set<T>`: the values of variables by value reference.

use super::entry::{args, guard, scalars, Fmi3Boolean, Fmi3Instance, Fmi3Status, ValueReference};
use crate::fmi::ffi::{in_slice, out_slice};
use crate::fmi::instance::CallResult;
use crate::fmi::model::Model;
use crate::fmi3::state::Func;
use crate::fmi3::Instance;

/// A C type of the values `fmi3Get<T>` and `fmi3Set<T>` pass, with what the instance does
/// with it: the one difference between the functions of each direction.
pub trait Values: Copy + 'static {
    /// `fmi3Get<T>` and `fmi3Set<T>` in the state table.
    const GET: Func;
    const SET: Func;

    /// The values of the variables `vrs`, one per element of `values`.
    fn get<M: Model>(i: &mut Instance<M>, vrs: &[u32], values: &mut [Self]) -> CallResult;

    /// Sets the variables `vrs`, one per element of `values`.
    fn set<M: Model>(i: &mut Instance<M>, vrs: &[u32], values: &[Self]) -> CallResult;
}

/// Float64: the Real variables.
impl Values for f64 {
    const GET: Func = Func::GetFloat64;
    const SET: Func = Func::SetFloat64;
    fn get<M: Model>(i: &mut Instance<M>, vrs: &[u32], values: &mut [f64]) -> CallResult {
        i.get_real(vrs, values)
    }
    fn set<M: Model>(i: &mut Instance<M>, vrs: &[u32], values: &[f64]) -> CallResult {
        i.set_real(vrs, values)
    }
}

/// Int32: the Integer variables.
impl Values for i32 {
    const GET: Func = Func::GetInt32;
    const SET: Func = Func::SetInt32;
    fn get<M: Model>(i: &mut Instance<M>, vrs: &[u32], values: &mut [i32]) -> CallResult {
        i.get_int(vrs, values, Some(false))
    }
    fn set<M: Model>(i: &mut Instance<M>, vrs: &[u32], values: &[i32]) -> CallResult {
        i.set_int(vrs, values, Some(false))
    }
}

/// Int64: the Enumerations (section 2.4.7.3).
impl Values for i64 {
    const GET: Func = Func::GetInt64;
    const SET: Func = Func::SetInt64;
    fn get<M: Model>(i: &mut Instance<M>, vrs: &[u32], values: &mut [i64]) -> CallResult {
        i.get_int(vrs, values, Some(true))
    }
    fn set<M: Model>(i: &mut Instance<M>, vrs: &[u32], values: &[i64]) -> CallResult {
        i.set_int(vrs, values, Some(true))
    }
}

/// Boolean (fmi3Boolean, read as a byte).
impl Values for Fmi3Boolean {
    const GET: Func = Func::GetBoolean;
    const SET: Func = Func::SetBoolean;
    fn get<M: Model>(i: &mut Instance<M>, vrs: &[u32], values: &mut [u8]) -> CallResult {
        i.get_boolean(vrs, values)
    }
    fn set<M: Model>(i: &mut Instance<M>, vrs: &[u32], values: &[u8]) -> CallResult {
        i.set_boolean(vrs, values)
    }
}

/// `fmi3Get<T>`: the values of `nvr` variables (`n_values` must be `nvr`).
///
/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `values` is NULL or valid for `n_values` values of `T` to be written.
pub unsafe fn get_values<M: Model, T: Values>(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, T::GET, |i| {
            let vrs = in_slice(vr, nvr, "valueReferences[]")?;
            let n = scalars(nvr, n_values)?;
            T::get(i, vrs, out_slice(values, n, "values[]")?)
        })
    }
}

/// `fmi3Set<T>`: sets `nvr` variables from `n_values` values (`n_values` must be `nvr`).
///
/// # Safety
/// As [`get_values`]'s, with `values` NULL or valid for `n_values` values of `T` to be read.
pub unsafe fn set_values<M: Model, T: Values>(
    c: Fmi3Instance,
    vr: *const ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, T::SET, |i| {
            let vrs = in_slice(vr, nvr, "valueReferences[]")?;
            let n = scalars(nvr, n_values)?;
            T::set(i, vrs, in_slice(values, n, "values[]")?)
        })
    }
}

/// The functions of [`get_values`] and [`set_values`], one pair per type the models have.
macro_rules! get_and_set {
    ($($get:ident, $set:ident: $t:ty;)*) => {
        $(
            /// [`get_values`] for this type.
            ///
            /// # Safety
            /// As [`get_values`]'s.
            pub unsafe fn $get<M: Model>(
                (c, vr, nvr, values, n_values): args::$get,
            ) -> Fmi3Status {
                // SAFETY: the caller meets get_values's `# Safety`, which is this function's.
                unsafe { get_values::<M, $t>(c, vr, nvr, values, n_values) }
            }

            /// [`set_values`] for this type.
            ///
            /// # Safety
            /// As [`set_values`]'s.
            pub unsafe fn $set<M: Model>(
                (c, vr, nvr, values, n_values): args::$set,
            ) -> Fmi3Status {
                // SAFETY: the caller meets set_values's `# Safety`, which is this function's.
                unsafe { set_values::<M, $t>(c, vr, nvr, values, n_values) }
            }
        )*
    };
}

get_and_set! {
    fmi3GetFloat64, fmi3SetFloat64: f64;
    fmi3GetInt32, fmi3SetInt32: i32;
    fmi3GetInt64, fmi3SetInt64: i64;
    fmi3GetBoolean, fmi3SetBoolean: Fmi3Boolean;
}

/// Getters and setters of the types the models have no variable of (String included):
/// fmi3OK for no value references, else fmi3Error naming the first.
macro_rules! no_variables {
    ($($name:ident, $func:ident, $what:literal;)*) => {
        $(
            /// # Safety
            /// The caller guarantees: `c` is NULL or a live instance of this FMU that no
            /// other call is using; `vr` is NULL or valid for `nvr` value references to be
            /// read. The values are not read.
            pub unsafe fn $name<M: Model>(
                (c, vr, nvr, _, n_values): args::$name,
            ) -> Fmi3Status {
                // SAFETY: the caller meets the `# Safety` above: what guard and the
                // pointer helpers need (they check NULL and lengths first).
                unsafe {
                    guard::<M>(c, Func::$func, |i| {
                        scalars(nvr, n_values)?;
                        i.no_variables($what, in_slice(vr, nvr, "valueReferences[]")?)
                    })
                }
            }
        )*
    };
}

no_variables! {
    fmi3GetFloat32, GetFloat32, "Float32";
    fmi3GetInt8, GetInt8, "Int8";
    fmi3GetUInt8, GetUInt8, "UInt8";
    fmi3GetInt16, GetInt16, "Int16";
    fmi3GetUInt16, GetUInt16, "UInt16";
    fmi3GetUInt32, GetUInt32, "UInt32";
    fmi3GetUInt64, GetUInt64, "UInt64";
    fmi3GetString, GetString, "String";
    fmi3SetFloat32, SetFloat32, "Float32";
    fmi3SetInt8, SetInt8, "Int8";
    fmi3SetUInt8, SetUInt8, "UInt8";
    fmi3SetInt16, SetInt16, "Int16";
    fmi3SetUInt16, SetUInt16, "UInt16";
    fmi3SetUInt32, SetUInt32, "UInt32";
    fmi3SetUInt64, SetUInt64, "UInt64";
    fmi3SetString, SetString, "String";
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `_value_sizes` is NULL or valid for `n_values` values of `usize` to be written.
/// - `_values` is NULL or valid for `n_values` values of `*const u8` to be written.
pub unsafe fn fmi3GetBinary<M: Model>(
    (c, vr, nvr, _value_sizes, _values, n_values): args::fmi3GetBinary,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetBinary, |i| {
            scalars(nvr, n_values)?;
            i.no_variables("Binary", in_slice(vr, nvr, "valueReferences[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `_value_sizes` is NULL or valid for `n_values` values of `usize` to be read.
/// - `_values` is NULL or valid for `n_values` values of `*const u8` to be read.
pub unsafe fn fmi3SetBinary<M: Model>(
    (c, vr, nvr, _value_sizes, _values, n_values): args::fmi3SetBinary,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SetBinary, |i| {
            scalars(nvr, n_values)?;
            i.no_variables("Binary", in_slice(vr, nvr, "valueReferences[]")?)
        })
    }
}
