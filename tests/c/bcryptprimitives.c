/*
 * A stand-in for Windows' bcryptprimitives.dll, for running the win64 binary under Wine in the
 * tests only (tests/python/test_platforms.py puts it beside the host executable; it is never
 * part of the FMU). Rust's standard library takes its random numbers (the keys of HashMap)
 * from ProcessPrng, which Windows 10 and later have and Wine 8 does not. This one fills the
 * buffer from RtlGenRandom (advapi32's SystemFunction036), which Wine has.
 *
 *   x86_64-w64-mingw32-gcc -shared -o bcryptprimitives.dll bcryptprimitives.c -ladvapi32
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG n = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, n)) return FALSE;
        data += n;
        length -= n;
    }
    return TRUE;
}
