/*
 * Test-only stand-in for Windows' bcryptprimitives.dll, for Wine before 8.13, which lacks its
 * ProcessPrng (Rust's standard library imports it since Rust 1.78; Windows 10 and newer have
 * it). It fills the buffer from advapi32's RtlGenRandom (SystemFunction036), which Wine has.
 * Built with MinGW by python_tests/test_platforms.py and put next to the test host only; it
 * is never part of the FMU.
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) {
            return FALSE;
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
