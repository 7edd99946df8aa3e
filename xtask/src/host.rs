//! A minimal FMI 2.0 Co-Simulation host for the demo: the packaged FMU's Linux binary,
//! loaded with libloading and driven through its C functions. It needs no C toolchain
//! beyond the linker, so the main job runs on a bare Rust installation; the tests keep the
//! `fmi` crate as the independent importer.

use parachute::fmi2::abi::{CallbackFunctions, LoggerFn};
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::io::Read;
use std::path::Path;

type Component = *mut c_void;
type Vr = *const c_uint;

/// The host's logger: errors to stderr. Stable Rust cannot define a variadic function;
/// this one takes the single `char*` the FMU passes after its "%s" format, which on x86-64
/// arrives exactly as a fixed argument would.
extern "C" fn log(
    _: *mut c_void,
    _: *const c_char,
    status: c_int,
    _: *const c_char,
    fmt: *const c_char,
    msg: *const c_char,
) {
    if status >= 2 && !fmt.is_null() && !msg.is_null() {
        // SAFETY: the FMU passes NUL-terminated strings valid for the call.
        eprintln!("FMU: {}", unsafe { CStr::from_ptr(msg) }.to_string_lossy());
    }
}

type Fixed =
    extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, *const c_char);

/// The FMU's functions this host calls.
struct Functions {
    instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const CallbackFunctions,
        c_int,
        c_int,
    ) -> Component,
    free: unsafe extern "C" fn(Component),
    setup: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> c_int,
    enter_init: unsafe extern "C" fn(Component) -> c_int,
    exit_init: unsafe extern "C" fn(Component) -> c_int,
    do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int,
    set_real: unsafe extern "C" fn(Component, Vr, usize, *const f64) -> c_int,
    set_integer: unsafe extern "C" fn(Component, Vr, usize, *const c_int) -> c_int,
    set_boolean: unsafe extern "C" fn(Component, Vr, usize, *const c_int) -> c_int,
    get_real: unsafe extern "C" fn(Component, Vr, usize, *mut f64) -> c_int,
    get_boolean: unsafe extern "C" fn(Component, Vr, usize, *mut c_int) -> c_int,
}

/// The packaged FMU's binary, loaded.
pub struct Library {
    lib: libloading::Library,
    f: Functions,
    guid: CString,
}

impl Library {
    /// Extracts `binaries/linux64/<id>.so` from `fmu` into `dir` and loads it.
    pub fn load(fmu: &Path, dir: &Path) -> Result<Library, String> {
        let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| e.to_string())?;
        let d = parachute::parachute_description::DESCRIPTION;
        let entry = format!("binaries/linux64/{}.so", d.model_identifier);
        let mut bytes = Vec::new();
        zip.by_name(&entry)
            .map_err(|e| format!("{entry}: {e}"))?
            .read_to_end(&mut bytes)
            .map_err(|e| e.to_string())?;
        std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
        let so = dir.join(format!("{}.so", d.model_identifier));
        std::fs::write(&so, bytes).map_err(|e| format!("{}: {e}", so.display()))?;
        Library::open(&so)
    }

    /// Loads a Parachute shared library (`binaries/linux64/Parachute.so`, or a cdylib).
    pub fn open(so: &Path) -> Result<Library, String> {
        Library::open_model(so, parachute::parachute_description::DESCRIPTION.guid)
    }

    /// Loads the shared library of the model whose GUID is `guid` (either FMU's cdylib).
    pub fn open_model(so: &Path, guid: &str) -> Result<Library, String> {
        // SAFETY: the library is this project's FMU binary; loading runs no initializers
        // beyond Rust's std.
        let lib = unsafe { libloading::Library::new(so) }.map_err(|e| e.to_string())?;
        macro_rules! sym {
            ($name:literal) => {
                // SAFETY: the FMU exports the symbol with the standard's signature, which
                // the field's type spells out; `lib` outlives the pointers (both in Self).
                *unsafe { lib.get(concat!($name, "\0").as_bytes()) }
                    .map_err(|e| format!("{}: {e}", $name))?
            };
        }
        let f = Functions {
            instantiate: sym!("fmi2Instantiate"),
            free: sym!("fmi2FreeInstance"),
            setup: sym!("fmi2SetupExperiment"),
            enter_init: sym!("fmi2EnterInitializationMode"),
            exit_init: sym!("fmi2ExitInitializationMode"),
            do_step: sym!("fmi2DoStep"),
            set_real: sym!("fmi2SetReal"),
            set_integer: sym!("fmi2SetInteger"),
            set_boolean: sym!("fmi2SetBoolean"),
            get_real: sym!("fmi2GetReal"),
            get_boolean: sym!("fmi2GetBoolean"),
        };
        let guid = CString::new(guid).map_err(|e| e.to_string())?;
        Ok(Library { lib, f, guid })
    }

    /// A new Co-Simulation instance.
    pub fn instantiate(&self) -> Result<Instance<'_>, String> {
        let callbacks = CallbackFunctions {
            // SAFETY: see `log`; both are `extern "C"` function pointers of the same size.
            logger: Some(unsafe { std::mem::transmute::<Fixed, LoggerFn>(log as Fixed) }),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        // SAFETY: NUL-terminated strings and a callback table that live for the call (the
        // FMU copies the table).
        let c = unsafe {
            (self.f.instantiate)(
                c"demo".as_ptr(),
                1,
                self.guid.as_ptr(),
                c"".as_ptr(),
                &callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err("fmi2Instantiate failed".into());
        }
        let _ = &self.lib;
        Ok(Instance { lib: self, c })
    }
}

/// One instance, freed on drop.
pub struct Instance<'a> {
    lib: &'a Library,
    c: Component,
}

fn check(status: c_int, what: &str) -> Result<(), String> {
    if status == 0 {
        Ok(())
    } else {
        Err(format!("{what} returned status {status}"))
    }
}

impl Instance<'_> {
    pub fn set_real(&mut self, vrs: &[u32], v: &[f64]) -> Result<(), String> {
        assert_eq!(vrs.len(), v.len());
        check(
            // SAFETY: `self.c` is a live instance of `self.lib`; the pointers are to live
            // values of the counts passed.
            unsafe { (self.lib.f.set_real)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) },
            "fmi2SetReal",
        )
    }

    pub fn set_integer(&mut self, vrs: &[u32], v: &[i32]) -> Result<(), String> {
        assert_eq!(vrs.len(), v.len());
        check(
            // SAFETY: `self.c` is a live instance of `self.lib`; the pointers are to live
            // values of the counts passed.
            unsafe { (self.lib.f.set_integer)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) },
            "fmi2SetInteger",
        )
    }

    pub fn set_boolean(&mut self, vr: u32, v: bool) -> Result<(), String> {
        let v = c_int::from(v);
        check(
            // SAFETY: `self.c` is a live instance of `self.lib`; the pointers are to live
            // values of the counts passed.
            unsafe { (self.lib.f.set_boolean)(self.c, &vr, 1, &v) },
            "fmi2SetBoolean",
        )
    }

    /// SetupExperiment (start 0, the stop time), then initialization.
    pub fn initialize(&mut self, stop: f64) -> Result<(), String> {
        check(
            // SAFETY: `self.c` is a live instance of `self.lib`.
            unsafe { (self.lib.f.setup)(self.c, 0, 0.0, 0.0, 1, stop) },
            "fmi2SetupExperiment",
        )?;
        check(
            // SAFETY: `self.c` is a live instance of `self.lib`.
            unsafe { (self.lib.f.enter_init)(self.c) },
            "fmi2EnterInitializationMode",
        )?;
        check(
            // SAFETY: `self.c` is a live instance of `self.lib`.
            unsafe { (self.lib.f.exit_init)(self.c) },
            "fmi2ExitInitializationMode",
        )
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        check(
            // SAFETY: `self.c` is a live instance of `self.lib`.
            unsafe { (self.lib.f.do_step)(self.c, t, h, 1) },
            "fmi2DoStep",
        )
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        assert_eq!(vrs.len(), out.len());
        check(
            // SAFETY: `self.c` is a live instance of `self.lib`; the pointers are to live
            // values of the counts passed.
            unsafe { (self.lib.f.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
            "fmi2GetReal",
        )
    }

    pub fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        let mut v = 0;
        check(
            // SAFETY: `self.c` is a live instance of `self.lib`; the pointers are to live
            // values of the counts passed.
            unsafe { (self.lib.f.get_boolean)(self.c, &vr, 1, &mut v) },
            "fmi2GetBoolean",
        )?;
        Ok(v != 0)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        // SAFETY: `self.c` is a live instance of `self.lib`.
        unsafe { (self.lib.f.free)(self.c) }
    }
}
