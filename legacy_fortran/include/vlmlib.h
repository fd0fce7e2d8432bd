/* vlmlib.h - the listed 1990 program (the vlmfig-legacy-listed executable:
 * TOO.FOR with listed/PANEL.FOR and listed/DATA.FOR) as a routine of the
 * static library vlmfig_legacy_listed_lib (legacy_fortran/vlmlib.f;
 * RESTORATION.md section 8), for the in-process benchmark of the listed case.
 *
 * Runs the program once. The three paths name the files the executable
 * writes: out6 its stdout (unit 6, the list-directed progress prints), out9
 * its fort.9 (unit 9, the OUT report), result its result.txt (VLMRES, schema
 * vlmfig-legacy-result/1). Each is replaced (a device such as /dev/null is
 * written into) and closed before the return; the three must be different
 * files (gfortran connects a file to one unit at a time). Every call starts
 * from the state the executable has at load time, so a repeated call writes
 * what the first wrote. Returns 0, or 2 with nothing computed: when a path
 * is empty or longer than 511 bytes or two paths are equal (nothing opened),
 * or when a file cannot be opened or is one of the others under another name
 * (the files opened before are left empty). A singular influence matrix ends
 * the process with exit code 3, as it ends the executable. Not reentrant. */
#ifndef VLMFIG_LEGACY_VLMLIB_H
#define VLMFIG_LEGACY_VLMLIB_H
#ifdef __cplusplus
extern "C" {
#endif
int vlmfig_legacy_listed_run(const char* out6, const char* out9, const char* result);
#ifdef __cplusplus
}
#endif
#endif
