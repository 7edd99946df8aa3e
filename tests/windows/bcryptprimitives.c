/* A stand-in for bcryptprimitives.dll, for wine only (tests/windows.rs puts it next to
 * host.exe; it is not part of the FMU).
 *
 * Rust's standard library on Windows (Rust >= 1.78, whose Windows targets need Windows 10 or
 * later) takes its random seeds from ProcessPrng in bcryptprimitives.dll, which every
 * Windows 10 and 11 has. Debian bookworm's wine 8.0 does not provide that DLL (wine 9 does),
 * so without this file the loader refuses Parachute.dll with error 126. ProcessPrng here
 * forwards to RtlGenRandom (advapi32's SystemFunction036), which wine has.
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG chunk = len > 0x10000000 ? 0x10000000 : (ULONG)len;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        len -= chunk;
    }
    return TRUE;
}
