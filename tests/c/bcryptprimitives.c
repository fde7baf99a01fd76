/*
 * A stand-in bcryptprimitives.dll for testing under wine ONLY; never shipped in an .fmu.
 *
 * Rust's std on Windows imports ProcessPrng from bcryptprimitives.dll (for random hash
 * seeds). Every Windows 10/11 has that DLL; wine 8 (Debian 12) does not, so a win64 FMU
 * binary fails to load there. tests/c/run builds this file with MinGW-w64 and puts it next
 * to master.exe (the application folder is searched first for a DLL's dependencies).
 * ProcessPrng fills the buffer from BCryptGenRandom (bcrypt.dll, which wine has) and, like
 * the real one, always reports success.
 */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG chunk = len > 0x10000000 ? 0x10000000 : (ULONG)len;
        if (BCryptGenRandom(NULL, data, chunk, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0) return FALSE;
        data += chunk;
        len -= chunk;
    }
    return TRUE;
}
