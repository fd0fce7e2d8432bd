# The faithful port of the 1990 listing (TOO.FOR + BLOK.FOR + PANEL.FOR +
# DATA.FOR), LAPACK in place of IMSL LEQT1F.  See RESTORATION.md, QUIRKS.md.
find_package(LAPACK REQUIRED)

set(VLMFIG_FORTRAN_WARN -Wall)
# Fixed form, 72 columns, no preprocessor (the upper-case .FOR ending would
# otherwise send the listing through cpp).
# A statement running past column 72 would be cut silently in fixed form: an
# error here, so that no restoration or variant can lose text that way.
set(VLMFIG_FORTRAN_BASE -ffixed-form -ffixed-line-length-72 -Werror=line-truncation)
# The checking build of RESTORATION.md: bounds, pointers, uninitialised
# locals as signalling NaN, traps on invalid / divide-by-zero / overflow.
set(VLMFIG_FORTRAN_CHECK -O0 -g -fcheck=all -finit-real=snan
    -finit-integer=-99999 -ffpe-trap=invalid,zero,overflow -fbacktrace
    CACHE INTERNAL "flags of the Fortran checking build")

set(LF ${CMAKE_CURRENT_SOURCE_DIR})

# -Wall stays on every compile of the port; its ~450 warnings per TOO.FOR
# compile are all of the kinds RESTORATION.md section 4 explains (W-1..W-5,
# patterns in documented_warnings.txt).  The compiler launcher
# tools/fortran_warnings_filter.sh writes each compile's full stderr to
# OBJECT.warnings.log and shows on the console only the rest: a warning of
# any other kind is printed and fails that compile.  A user launcher
# (CMAKE_Fortran_COMPILER_LAUNCHER, e.g. ccache) runs after it.
find_program(VLMFIG_BASH bash REQUIRED)
set(VLMFIG_FORTRAN_LAUNCHER ${VLMFIG_BASH} ${LF}/tools/fortran_warnings_filter.sh
    ${LF}/documented_warnings.txt ${CMAKE_Fortran_COMPILER_LAUNCHER}
    CACHE INTERNAL "compiler launcher of the Fortran port: documented -Wall kinds to a log")
set(LEGACY_COMMON_SRC ${LF}/vlmfix.f ${LF}/leqt1f_lapack.f)

# add_legacy_exe(NAME TOO_SOURCE INCLUDE_DIR CHECKING EXTRA_SOURCES...)
function(add_legacy_exe name too incdir checking)
  add_executable(${name} ${too} ${LEGACY_COMMON_SRC} ${ARGN})
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE Fortran
    Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mod_${name}
    Fortran_PREPROCESS OFF
    Fortran_COMPILER_LAUNCHER "${VLMFIG_FORTRAN_LAUNCHER}")
  # INCLUDE 'PANEL.FOR'/'DATA.FOR' resolve in incdir; 'BLOK.FOR' in ${LF}.
  target_include_directories(${name} PRIVATE ${incdir} ${LF})
  target_compile_options(${name} PRIVATE ${VLMFIG_FORTRAN_BASE} ${VLMFIG_FORTRAN_WARN})
  if(checking)
    target_compile_options(${name} PRIVATE ${VLMFIG_FORTRAN_CHECK})
  endif()
  target_link_libraries(${name} PRIVATE ${LAPACK_LIBRARIES})
endfunction()

# 1. The 1990 program as printed: PANEL.FOR and DATA.FOR compiled in.
add_legacy_exe(vlmfig-legacy-listed ${LF}/TOO.FOR ${LF}/listed OFF)
# 2. The same TOO.FOR, PANEL.FOR/DATA.FOR replaced by a NAMELIST read.
add_legacy_exe(vlmfig-legacy ${LF}/TOO.FOR ${LF}/nml OFF ${LF}/vlmnml.f)
# 3. Checking builds of both (tests run these).
add_legacy_exe(vlmfig-legacy-listed-check ${LF}/TOO.FOR ${LF}/listed ON)
add_legacy_exe(vlmfig-legacy-check ${LF}/TOO.FOR ${LF}/nml ON ${LF}/vlmnml.f)

# 4. Alternative readings of ambiguous scan passages (RESTORATION.md,
#    "Ambiguous readings").  Each is TOO.FOR with one passage replaced; the
#    replacement must match exactly once, so a change to TOO.FOR that breaks
#    the pattern fails the configure step instead of building a wrong variant.
file(READ ${LF}/TOO.FOR VLMFIG_TOO_TEXT)
# The variants (and the library of section 6) are written at configure time
# from TOO.FOR's text, and the BLOK.FOR check below reads BLOK.FOR: an edit
# of either re-runs the configure step on the next build, which rewrites the
# variant sources (configure_file: only those whose text changed), so
# vlmfig-legacy-alt-* and vlmfig_legacy_listed_lib are rebuilt (issue 24).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LF}/TOO.FOR ${LF}/BLOK.FOR)
# write_too_variant(TAG OUT OLD1 NEW1 [OLD2 NEW2 ...]): writes TOO.FOR with
# every OLD replaced by its NEW to alt/TOO_TAG.FOR (path in OUT); every OLD
# must occur in TOO.FOR exactly once.
function(write_too_variant tag outvar)
  set(txt "${VLMFIG_TOO_TEXT}")
  set(pairs ${ARGN})
  list(LENGTH pairs npairs)
  math(EXPR last "${npairs} - 1")
  foreach(i RANGE 0 ${last} 2)
    math(EXPR j "${i} + 1")
    list(GET pairs ${i} old)
    list(GET pairs ${j} new)
    string(FIND "${txt}" "${old}" pos)
    string(FIND "${txt}" "${old}" rpos REVERSE)
    if(pos EQUAL -1 OR NOT pos EQUAL rpos)
      message(FATAL_ERROR "variant ${tag}: pattern must occur exactly once in TOO.FOR: ${old}")
    endif()
    string(REPLACE "${old}" "${new}" txt "${txt}")
  endforeach()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/alt/TOO_${tag}.FOR)
  file(WRITE ${out}.tmp "${txt}")
  configure_file(${out}.tmp ${out} COPYONLY)
  set(${outvar} ${out} PARENT_SCOPE)
endfunction()
# add_alt_reading(TAG OLD1 NEW1 [OLD2 NEW2 ...]): write_too_variant, built
# as the namelist executable vlmfig-legacy-alt-TAG.
function(add_alt_reading tag)
  write_too_variant(${tag} out ${ARGN})
  add_legacy_exe(vlmfig-legacy-alt-${tag} ${out} ${LF}/nml OFF ${LF}/vlmnml.f)
endfunction()
# A1: truncation-branch induced angle at node I (as the scan shows) not 1.
add_alt_reading(wi-node-i
  "      DO 4566 II=1,NSPAN\n      II1=II+1\n      WI(II)=-(COSUMZ(1,II)+COSUMZ(1,II1))/2.0"
  "      DO 4566 II=1,NSPAN\n      II1=II+1\n      WI(II)=-(COSUMZ(I,II)+COSUMZ(I,II1))/2.0")
# A2: right-line sidewash from line II (= I) instead of I1 = I+1.
add_alt_reading(vec2r-ii
  "      VEC2R(2,I)=COSUMY(K,I1)"
  "      VEC2R(2,I)=COSUMY(K,II)")
# A3: FOUND's crank test with an absolute value.
add_alt_reading(found-dabs
  "(CRAN(1)-CORE) .LT. .0000001"
  "DABS(CRAN(1)-CORE) .LT. .0000001")
# A5: VPITCH's strip station read as printed, YCP(I,J) with the COMMON I
#     (= NSPAN at the call) instead of YCP(1,J) as VORTEX has it.
add_alt_reading(vpitch-ycp-i
  "      CORE=YCP(1,J)\n      CALL FOUND\n      CONVRT=DCOS(ALPHA)/DSIN(XWEE)\n      TEMVIT"
  "      CORE=YCP(I,J)\n      CALL FOUND\n      CONVRT=DCOS(ALPHA)/DSIN(XWEE)\n      TEMVIT")
# A4: LOT = 5 of FLAPTE takes XTER(1), as the scan shows, not XTER(I).
add_alt_reading(xter-1
  "      XPOIN=XTER(I)\n      YPOIN=YTER(I)"
  "      XPOIN=XTER(1)\n      YPOIN=YTER(I)")

# 5. What-if builds: one quirk of QUIRKS.md corrected at a time, to measure
#    its size in the port itself.  These are NOT readings of the listing and
#    NOT the reference variant (that lives in modern/); they exist so that
#    QUIRKS.md can state effects that anyone can re-run.
# Q1: exact mirror image in the ground plane.
add_alt_reading(whatif-exact-image
  "      QX=XSEC-RADIUS*DCOS(2.*ALPHA)\n      QZ=-PIGW-RADIUS*DSIN(2.*ALPHA)*DCOS(2.*ALPHA)\n      RADIUS=(1.0-PIGX)+SECDIS\n      QU=XSEC-RADIUS*DCOS(2.*ALPHA)\n      QW=-PIGZ-RADIUS*DSIN(2.*ALPHA)*DCOS(2.*ALPHA)\n      END IF\n      IF (ILOC .EQ. 4)"
  "      QX=XSEC-RADIUS*DCOS(2.*ALPHA)+PIGW*DSIN(2.*ALPHA)\n      QZ=-PIGW*DCOS(2.*ALPHA)-RADIUS*DSIN(2.*ALPHA)\n      RADIUS=(1.0-PIGX)+SECDIS\n      QU=XSEC-RADIUS*DCOS(2.*ALPHA)+PIGZ*DSIN(2.*ALPHA)\n      QW=-PIGZ*DCOS(2.*ALPHA)-RADIUS*DSIN(2.*ALPHA)\n      END IF\n      IF (ILOC .EQ. 4)"
  "      QU=XSEC-RADIUS*DCOS(2.*ALPHA)\n      QW=-PIGW-RADIUS*DSIN(2.*ALPHA)*DCOS(2.*ALPHA)\n      RADIUS=(1.0-PIGX)+SECDIS\n      QX=XSEC-RADIUS*DCOS(2.*ALPHA)\n      QZ=-PIGZ-RADIUS*DSIN(2.*ALPHA)*DCOS(2.*ALPHA)"
  "      QU=XSEC-RADIUS*DCOS(2.*ALPHA)+PIGW*DSIN(2.*ALPHA)\n      QW=-PIGW*DCOS(2.*ALPHA)-RADIUS*DSIN(2.*ALPHA)\n      RADIUS=(1.0-PIGX)+SECDIS\n      QX=XSEC-RADIUS*DCOS(2.*ALPHA)+PIGZ*DSIN(2.*ALPHA)\n      QZ=-PIGZ*DCOS(2.*ALPHA)-RADIUS*DSIN(2.*ALPHA)")
# Q5: wake velocities from all bound vortices (zero the sums only once).
add_alt_reading(whatif-all-bound
  "      IF (MILO .EQ. 1) THEN\n      IF (ILOC .EQ. 1) THEN\n      COSUMX(L,J)=0.0\n      COSUMY(L,J)=0.0\n      COSUMZ(L,J)=0.0\n      END IF\n      END IF\n      CALL CROSS"
  "      IF (MILO .EQ. 1 .AND. MATT .EQ. 1 .AND. I .EQ. 1) THEN\n      IF (ILOC .EQ. 1) THEN\n      COSUMX(L,J)=0.0\n      COSUMY(L,J)=0.0\n      COSUMZ(L,J)=0.0\n      END IF\n      END IF\n      CALL CROSS"
  "      IF (MILO .EQ. 1) THEN\n      IF (ILOC .EQ. 1) THEN\n      COSUMX(L,J)=0.0\n      COSUMY(L,J)=0.0\n      COSUMZ(L,J)=0.0\n      END IF\n      END IF\nC\n      CALL CROSS"
  "      IF (MILO .EQ. 1 .AND. MATT .EQ. 1 .AND. I .EQ. 1) THEN\n      IF (ILOC .EQ. 1) THEN\n      COSUMX(L,J)=0.0\n      COSUMY(L,J)=0.0\n      COSUMZ(L,J)=0.0\n      END IF\n      END IF\nC\n      CALL CROSS")
# Q7: potential-moment lever arm at the bound vortex (mid-point) not the CP.
add_alt_reading(whatif-arm-bound
  "      PPIT=GAMMA(L,J)*DCOS(ALPHA)*(CMOM-XCP(L,J))+PPIT"
  "      PPIT=GAMMA(L,J)*DCOS(ALPHA)*\n     1 (CMOM-.5*(XVLLFT(L,J)+XVLRGT(L,J)))+PPIT")
# Q8: deflected normals already in the first influence pass.
add_alt_reading(whatif-first-normals
  "      CALL ZWAKEIN\n      DO WHILE (ITER .NE. 0)"
  "      CALL ZWAKEIN\n      CALL CNDNS2\n      DO WHILE (ITER .NE. 0)")
# Q9: FLAPTE moves the TE points for any NCHORD.
add_alt_reading(whatif-te-nchord
  "      IF (LOT .EQ. 4) THEN\n      IF (K .EQ. 5) THEN\n      XPOIN"
  "      IF (LOT .EQ. 4) THEN\n      IF (K .EQ. NCHORD) THEN\n      XPOIN"
  "      IF (LOT .EQ. 5) THEN\n      IF (K .EQ. 5) THEN\n      XPOIN"
  "      IF (LOT .EQ. 5) THEN\n      IF (K .EQ. NCHORD) THEN\n      XPOIN"
  "      IF (LOT .EQ. 4) THEN\n      IF (K .EQ. 5) THEN\n      ZTEL"
  "      IF (LOT .EQ. 4) THEN\n      IF (K .EQ. NCHORD) THEN\n      ZTEL"
  "      IF (LOT .EQ. 5) THEN\n      IF (K .EQ. 5) THEN\n      ZTER"
  "      IF (LOT .EQ. 5) THEN\n      IF (K .EQ. NCHORD) THEN\n      ZTER")

# 6. The listed program as a static library callable from C/C++, for the
#    in-process benchmark of the listed case (bench/vlmfig_bench.cpp,
#    BM_ListedPort; RESTORATION.md section 8).  TOO.FOR with three passages
#    replaced, none of them arithmetic: the main program becomes SUBROUTINE
#    VLMPRG, its STOP a RETURN, and ZWAKEIN's DATA-initialised convergence
#    flags move to a named COMMON so that vlmlib.f can give every call the
#    zero flags the executable has at load time.  vlmlib.f's BIND(C) entry
#    vlmfig_legacy_listed_run (vlmlib.h) restores that load-time state,
#    connects units 6 and 9 to the files it is given, and calls VLMPRG.
write_too_variant(listed-lib too_lib
  "C\n      IMPLICIT DOUBLE PRECISION (A-H,O-Z)\n      INCLUDE 'BLOK.FOR'\nC 28 IN\n"
  "C\n      SUBROUTINE VLMPRG\n      IMPLICIT DOUBLE PRECISION (A-H,O-Z)\n      INCLUDE 'BLOK.FOR'\nC 28 IN\n"
  "      CALL VLMRES\n      STOP\n      END\n"
  "      CALL VLMRES\n      RETURN\n      END\n"
  "      DATA NODEL/200*0/,NODER/200*0/\n"
  "      COMMON /VLMZWK/ NODEL,NODER\n")
# vlmlib.f zeroes the blank COMMON from its first object to one past its
# last; that first object must be BLOK.FOR's NSPAN.
file(READ ${LF}/BLOK.FOR _blok)
string(FIND "${_blok}" "COMMON" _c1)
string(FIND "${_blok}" "      COMMON NSPAN," _c2)
if(NOT _c2 EQUAL -1)
  math(EXPR _c2 "${_c2} + 6")
endif()
if(NOT _c1 EQUAL _c2)
  message(FATAL_ERROR "vlmlib.f assumes BLOK.FOR's first COMMON statement begins 'COMMON NSPAN,'")
endif()
add_library(vlmfig_legacy_listed_lib STATIC ${too_lib} ${LEGACY_COMMON_SRC} ${LF}/vlmlib.f)
set_target_properties(vlmfig_legacy_listed_lib PROPERTIES LINKER_LANGUAGE Fortran
  Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mod_vlmfig_legacy_listed_lib
  Fortran_PREPROCESS OFF
  Fortran_COMPILER_LAUNCHER "${VLMFIG_FORTRAN_LAUNCHER}")
target_include_directories(vlmfig_legacy_listed_lib PRIVATE ${LF}/listed ${LF})
target_include_directories(vlmfig_legacy_listed_lib INTERFACE ${LF}/include)
target_compile_options(vlmfig_legacy_listed_lib PRIVATE ${VLMFIG_FORTRAN_BASE} ${VLMFIG_FORTRAN_WARN})
target_link_libraries(vlmfig_legacy_listed_lib PUBLIC ${LAPACK_LIBRARIES})
