//! What every version's C functions share: turning the host's pointers into references,
//! slices and strings (each an `unsafe fn` whose `# Safety` section says what the standard
//! guarantees), and the shell around an instance (the reentrancy guard, panics caught, a
//! deferred free). With `fmi2::abi` and `fmi3::abi`, the only modules with `unsafe`.
//!
//! - Every instance function runs inside [`guard`]: it refuses a call on an instance that
//!   is already inside a call (a logger that calls back into the FMU), so no second `&mut`
//!   to an instance can exist; it catches every panic; errors go to the logger.
//! - Freeing an instance from inside a call on it is deferred until that call returns.

use super::call::CallError;
use super::instance::{CallResult, Done, Handle, Instance, LogFn, Status, Version};
use super::model::Model;
use std::cell::UnsafeCell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;
use std::sync::atomic::{AtomicBool, Ordering};

/// A text as a C string (a NUL inside becomes U+FFFD, so nothing is cut short).
pub fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{fffd}")).unwrap_or_default()
}

/// Reads a C string argument.
///
/// # Safety
/// `p` is NULL or points to a NUL-terminated string that stays valid for `'a`.
pub unsafe fn c_str<'a>(p: *const c_char, what: &str) -> Result<&'a str, CallError> {
    if p.is_null() {
        return Err(CallError::Argument(format!("{what} is NULL")));
    }
    // SAFETY: non-NULL, and NUL-terminated and valid for 'a by this function's contract.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| CallError::Argument(format!("{what} is not UTF-8")))
}

fn check_len<T>(n: usize, what: &str) -> Result<(), CallError> {
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        Err(CallError::Argument(impossible_length(what, n)))
    } else {
        Ok(())
    }
}

#[cold]
fn impossible_length(what: &str, n: usize) -> String {
    format!("{what} has an impossible length {n}")
}

#[cold]
fn null_array(what: &str, n: usize) -> String {
    format!("{what} is NULL with {n} elements")
}

/// An input array of `n` elements.
///
/// # Safety
/// `p` is NULL or points to `n` initialized elements that stay valid and unmodified for `'a`.
pub unsafe fn in_slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], CallError> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(CallError::Argument(null_array(what, n)));
    }
    check_len::<T>(n, what)?;
    // SAFETY: non-NULL, n elements valid for 'a by this function's contract, and n·size
    // fits in isize (checked).
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// An output array of `n` elements.
///
/// # Safety
/// `p` is NULL or points to `n` writable elements that nothing else accesses for `'a`.
pub unsafe fn out_slice<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], CallError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(CallError::Argument(null_array(what, n)));
    }
    check_len::<T>(n, what)?;
    // SAFETY: non-NULL, n writable elements with no other access for 'a by this function's
    // contract, and n·size fits in isize (checked).
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// Writes one value through an output pointer.
///
/// # Safety
/// `p` is NULL or points to writable storage for a `T`.
pub unsafe fn write_out<T>(p: *mut T, v: T, what: &str) -> Result<(), CallError> {
    if p.is_null() {
        return Err(CallError::Argument(format!("{what} is NULL")));
    }
    // SAFETY: non-NULL and writable by this function's contract.
    unsafe { p.write(v) };
    Ok(())
}

/// Ok if the output pointer `p` is not NULL: a function checks every output it will write
/// before it does anything, so a NULL output never follows a call that has already acted.
pub fn required<T>(p: *mut T, what: &str) -> Result<(), CallError> {
    if p.is_null() {
        Err(CallError::Argument(format!("{what} is NULL")))
    } else {
        Ok(())
    }
}

/// An FMU state as the host passes it: an opaque pointer (fmi2FMUstate, fmi3FMUState).
pub type FmuState = *mut c_void;

/// Reads the FMU-state variable a host passes by pointer (NULL handle: none yet).
///
/// # Safety
/// `state` is NULL or points to a readable FMU-state pointer.
pub unsafe fn existing(state: *mut FmuState) -> Result<Option<Handle>, CallError> {
    if state.is_null() {
        return Err(CallError::FmuState("FMUstate pointer is NULL".into()));
    }
    // SAFETY: non-NULL and readable by this function's contract.
    let h = unsafe { state.read() }.addr();
    Ok((h != 0).then_some(h))
}

/// An FMU-state handle as the pointer the host keeps: a number, never dereferenced (so it
/// carries no provenance).
pub fn handle_ptr(h: Handle) -> FmuState {
    ptr::without_provenance_mut(h)
}

/// The message of a caught panic.
pub fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// What an instance pointer (fmi2Component, fmi3Instance) points to: the instance, and what
/// guards it.
///
/// The flags are atomic: the standard forbids concurrent calls on one instance, but a host
/// that makes them by mistake gets each refused (one call runs, the others answer Error),
/// never two references to the instance at once.
pub struct Shell<M: Model, V: Version> {
    /// Inside a call on this instance.
    busy: AtomicBool,
    /// Inside the logging of a refused reentrant call (so a logger that keeps calling in
    /// cannot recurse without end).
    refusing: AtomicBool,
    /// The host freed the instance during a call; free when that call returns.
    free_pending: AtomicBool,
    /// The host's logger, for what is logged while the instance is busy.
    log: LogFn,
    instance: UnsafeCell<Instance<M, V>>,
}

impl<M: Model, V: Version> Shell<M, V> {
    /// A new instance behind its shell, as the pointer the host keeps (freed by [`free`]).
    pub fn into_raw(log: LogFn, instance: Instance<M, V>) -> *mut c_void {
        let shell = Shell {
            busy: AtomicBool::new(false),
            refusing: AtomicBool::new(false),
            free_pending: AtomicBool::new(false),
            log,
            instance: UnsafeCell::new(instance),
        };
        Box::into_raw(Box::new(shell)) as *mut c_void
    }

    #[cold]
    fn refuse_reentrant(&self, func: V::Func) -> Status {
        if !self.refusing.swap(true, Ordering::Acquire) {
            let msg = format!(
                "{}: refused: called while another call on this instance is running (from its logger, or from another thread)",
                V::name(func)
            );
            (self.log)(Status::Error, "logStatusError", &msg);
            self.refusing.store(false, Ordering::Release);
        }
        Status::Error
    }
}

/// The guard every instance function goes through: NULL and reentrancy checks, the state
/// machine (in [`Instance::call`]), panics caught, a deferred free.
///
/// # Safety
/// `c` is NULL or a pointer returned by [`Shell::into_raw`] for this `M` and `V` and not
/// yet freed; calls on one instance are not concurrent (FMI 2.0 §2.1.5, FMI 3.0 §2.2.1).
#[inline(always)]
pub unsafe fn guard<M: Model, V: Version>(
    c: *mut c_void,
    func: V::Func,
    f: impl FnOnce(&mut Instance<M, V>) -> CallResult,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    let shell_ptr = c as *mut Shell<M, V>;
    // SAFETY: a live shell by this function's contract. Only a shared reference is made;
    // the instance itself is reached through the UnsafeCell below.
    let shell = unsafe { &*shell_ptr };
    // Acquire: what the previous call did to the instance happens before this one
    if shell.busy.swap(true, Ordering::Acquire) {
        return shell.refuse_reentrant(func);
    }
    // SAFETY: `busy` was false and this call set it, atomically, so no other reference to
    // the instance exists (reentrant and concurrent calls are refused above); this is the
    // only one until busy is reset.
    let inst = unsafe { &mut *shell.instance.get() };
    let status = match catch_unwind(AssertUnwindSafe(|| inst.call(func, f))) {
        Ok(s) => s,
        Err(p) => {
            let msg = format!("{}: internal error: {}", V::name(func), panic_text(&*p));
            catch_unwind(AssertUnwindSafe(|| inst.fail(&msg))).unwrap_or(Status::Error)
        }
    };
    shell.busy.store(false, Ordering::Release);
    if shell.free_pending.load(Ordering::Acquire) {
        // SAFETY: the host freed the instance during this call; no reference to it is used
        // after this point, and it came from Box::into_raw in Shell::into_raw.
        drop(unsafe { Box::from_raw(shell_ptr) });
    }
    status
}

/// Frees an instance (fmi2FreeInstance, fmi3FreeInstance); from inside a call on it, when
/// that call returns.
///
/// # Safety
/// `c` is NULL or a live pointer from [`Shell::into_raw`] for this `M` and `V`; the host
/// does not use it after this call.
pub unsafe fn free<M: Model, V: Version>(c: *mut c_void) {
    if c.is_null() {
        return;
    }
    let shell_ptr = c as *mut Shell<M, V>;
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: a live shell by this function's contract (shared reference only).
        let shell = unsafe { &*shell_ptr };
        if shell.busy.load(Ordering::Acquire) {
            shell.free_pending.store(true, Ordering::Release);
            return;
        }
        // SAFETY: not busy, so no reference to the shell is live; it came from
        // Box::into_raw in Shell::into_raw and the host gives it up here.
        drop(unsafe { Box::from_raw(shell_ptr) });
    }));
}

// ------------------------------------------------------------------------------------------
// The FMU-state functions, the same in both versions (fmi2…FMUstate, fmi3…FMUState)
// ------------------------------------------------------------------------------------------

/// GetFMUstate: a new state of the instance, or the one `*state` names overwritten.
///
/// # Safety
/// `state` is NULL or points to a readable and writable FMU-state pointer.
pub unsafe fn get_fmu_state<M: Model, V: Version>(
    i: &mut Instance<M, V>,
    state: *mut FmuState,
) -> CallResult {
    // SAFETY: forwarded contract.
    unsafe {
        let h = i.get_fmu_state(existing(state)?)?;
        write_out(state, handle_ptr(h), "FMU state")?;
    }
    Ok(Done::Ok)
}

/// SetFMUstate.
pub fn set_fmu_state<M: Model, V: Version>(i: &mut Instance<M, V>, state: FmuState) -> CallResult {
    if state.is_null() {
        return Err(CallError::FmuState("the FMU state is NULL".into()));
    }
    i.set_fmu_state(state.addr())
}

/// FreeFMUstate: freeing NULL is a no-op; the host's pointer is set to NULL.
///
/// # Safety
/// `state` is NULL or points to a readable and writable FMU-state pointer.
pub unsafe fn free_fmu_state<M: Model, V: Version>(
    i: &mut Instance<M, V>,
    state: *mut FmuState,
) -> CallResult {
    // SAFETY: forwarded contract.
    unsafe {
        let Some(h) = existing(state)? else {
            return Ok(Done::Ok);
        };
        i.free_fmu_state(h)?;
        write_out(state, ptr::null_mut(), "FMU state")?;
    }
    Ok(Done::Ok)
}

/// SerializedFMUstateSize.
///
/// # Safety
/// `size` is NULL or points to a writable `usize`.
pub unsafe fn serialized_size<M: Model, V: Version>(
    i: &mut Instance<M, V>,
    state: FmuState,
    size: *mut usize,
) -> CallResult {
    let bytes = i.serialize_fmu_state(state.addr())?;
    // SAFETY: forwarded contract.
    unsafe { write_out(size, bytes.len(), "size")? };
    Ok(Done::Ok)
}

/// SerializeFMUstate into the host's `size` bytes at `out`.
///
/// # Safety
/// `out` is NULL or points to `size` writable bytes that nothing else accesses.
pub unsafe fn serialize<M: Model, V: Version>(
    i: &mut Instance<M, V>,
    state: FmuState,
    out: *mut u8,
    size: usize,
) -> CallResult {
    let bytes = i.serialize_fmu_state(state.addr())?;
    if size < bytes.len() {
        return Err(CallError::Argument(format!(
            "size = {size} is smaller than the state's {} bytes",
            bytes.len()
        )));
    }
    // SAFETY: forwarded contract; bytes.len() <= size.
    unsafe { out_slice(out, bytes.len(), "serializedState[]")? }.copy_from_slice(&bytes);
    Ok(Done::Ok)
}

/// DeSerializeFMUstate: the host's `size` bytes at `data`, untrusted, into a new state or
/// the one `*state` names.
///
/// # Safety
/// `data` is NULL or points to `size` readable bytes; `state` is NULL or points to a
/// readable and writable FMU-state pointer.
pub unsafe fn deserialize<M: Model, V: Version>(
    i: &mut Instance<M, V>,
    data: *const u8,
    size: usize,
    state: *mut FmuState,
) -> CallResult {
    // SAFETY: forwarded contract.
    unsafe {
        let data = in_slice(data, size, "serializedState[]")?;
        let h = i.deserialize_fmu_state(data, existing(state)?)?;
        write_out(state, handle_ptr(h), "FMU state")?;
    }
    Ok(Done::Ok)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_caught_panic_is_told_by_its_message() {
        let text = |f: fn()| panic_text(&*catch_unwind(f).unwrap_err());
        assert_eq!(text(|| panic!("a literal")), "a literal");
        assert_eq!(text(|| panic!("formatted {}", 1)), "formatted 1");
        assert_eq!(text(|| std::panic::panic_any(7_u8)), "unknown panic");
    }

    #[test]
    fn a_nul_inside_a_text_does_not_cut_it_short() {
        assert_eq!(c_string("a\0b").to_str().unwrap(), "a\u{fffd}b");
    }
}
