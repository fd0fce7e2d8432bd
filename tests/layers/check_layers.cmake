# check_layers.cmake - run by ctest (tests/layers/CMakeLists.txt) with
# -DLAYERS_FILE (BUILD/layers.cmake, written by modern/CMakeLists.txt: each
# library's sources and public headers, and its link libraries) and
# -DINCLUDE_DIR (modern/include). With -DSELF_TEST_DIR it checks instead
# that the rules below catch a broken layering.
#
# Rules:
#   1. The solver library (vlmfig) links no tool library (vlmfig_io,
#      vlmfig_plot, vlmfig_report, vlmfig_tools).
#   2. The links between the libraries have no cycle.
#   3. A source or public header includes only vlmfig/ headers of its own
#      library or of a library its library links (directly or not).
cmake_minimum_required(VERSION 3.20)

set(LAYERS vlmfig vlmfig_io vlmfig_plot vlmfig_report)

# Link names as written in the targets -> library names; others dropped.
function(layer_links out t)
  set(links "")
  foreach(l IN LISTS LAYER_${t}_LINKS)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" l "${l}")
    string(REGEX REPLACE "^vlmfig::vlmfig$" "vlmfig" l "${l}")
    string(REGEX REPLACE "^vlmfig::tools$" "vlmfig_tools" l "${l}")
    if(l IN_LIST LAYERS OR l STREQUAL "vlmfig_tools")
      list(APPEND links ${l})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES links)
  set(${out} "${links}" PARENT_SCOPE)
endfunction()

# Sets ${errors_out} to the violations (empty: none) and ${count_out} to
# the number of vlmfig/ includes checked.
function(check_layers errors_out count_out)
  set(errors "")
  set(count 0)
  # Direct links, and the transitive closure (each library reaches itself).
  foreach(t IN LISTS LAYERS)
    layer_links(direct_${t} ${t})
    if("vlmfig_tools" IN_LIST direct_${t})
      list(APPEND errors "${t} links vlmfig_tools (every layer): link the layers it needs")
      list(REMOVE_ITEM direct_${t} vlmfig_tools)
    endif()
    set(reach_${t} ${t} ${direct_${t}})
  endforeach()
  foreach(round RANGE 4)
    foreach(t IN LISTS LAYERS)
      foreach(d IN LISTS reach_${t})
        list(APPEND reach_${t} ${reach_${d}})
      endforeach()
      list(REMOVE_DUPLICATES reach_${t})
    endforeach()
  endforeach()
  # 1. The solver stands alone.
  foreach(t IN LISTS reach_vlmfig)
    if(NOT t STREQUAL "vlmfig")
      list(APPEND errors "the solver library vlmfig links the tool library ${t}")
    endif()
  endforeach()
  # 2. No cycle: no library reached back from one of its links.
  foreach(t IN LISTS LAYERS)
    foreach(d IN LISTS direct_${t})
      if(NOT d STREQUAL t AND t IN_LIST reach_${d})
        list(APPEND errors "link cycle: ${t} links ${d}, which links ${t}")
      endif()
    endforeach()
  endforeach()
  # 3. Includes follow the links.
  foreach(t IN LISTS LAYERS)
    foreach(f IN LISTS LAYER_${t}_FILES)
      if(f MATCHES "\\.hpp$")
        file(RELATIVE_PATH rel ${INCLUDE_DIR} ${f})
        set(owner_${rel} ${t})
      endif()
    endforeach()
  endforeach()
  foreach(t IN LISTS LAYERS)
    foreach(f IN LISTS LAYER_${t}_FILES)
      file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]vlmfig/[^>\"]+[>\"]")
      foreach(line IN LISTS lines)
        string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"](vlmfig/[^>\"]+)[>\"].*$" "\\1" h "${line}")
        math(EXPR count "${count} + 1")
        if(NOT DEFINED owner_${h})
          list(APPEND errors "${f} includes ${h}, which is no library's public header")
        elseif(NOT owner_${h} IN_LIST reach_${t})
          list(APPEND errors "${f} (library ${t}) includes ${h} of ${owner_${h}}, which ${t} does not link")
        endif()
      endforeach()
    endforeach()
  endforeach()
  set(${errors_out} "${errors}" PARENT_SCOPE)
  set(${count_out} ${count} PARENT_SCOPE)
endfunction()

include(${LAYERS_FILE})
foreach(t IN LISTS LAYERS)
  if(NOT LAYER_${t}_FILES)
    message(FATAL_ERROR "layers: ${LAYERS_FILE} lists no files for ${t}")
  endif()
endforeach()

if(NOT DEFINED SELF_TEST_DIR)
  check_layers(errors count)
  if(count LESS 50)
    message(FATAL_ERROR "layers: only ${count} vlmfig/ includes found (is the file list right?)")
  endif()
  if(errors)
    list(JOIN errors "\n  " text)
    message(FATAL_ERROR "layers: the library layering is broken (modern/CMakeLists.txt):\n  ${text}")
  endif()
  message(STATUS "layers: ok (${count} vlmfig/ includes checked; the solver links no tool library)")
  return()
endif()

# Self test: each broken layering must be reported.
file(REMOVE_RECURSE ${SELF_TEST_DIR})
file(MAKE_DIRECTORY ${SELF_TEST_DIR})
set(failures "")
macro(expect_error what pattern)
  check_layers(errors count)
  list(JOIN errors "\n" text)
  if(NOT text MATCHES "${pattern}")
    list(APPEND failures "${what}: not reported (got: ${text})")
  endif()
endmacro()
# a. A solver source that includes a report header.
set(saved_files "${LAYER_vlmfig_FILES}")
file(WRITE ${SELF_TEST_DIR}/uses_report.cpp "#include \"vlmfig/analysis.hpp\"\n#include \"vlmfig/report/report.hpp\"\n")
list(APPEND LAYER_vlmfig_FILES ${SELF_TEST_DIR}/uses_report.cpp)
expect_error("solver source including report/report.hpp"
             "uses_report.cpp .library vlmfig. includes vlmfig/report/report.hpp of vlmfig_report")
set(LAYER_vlmfig_FILES "${saved_files}")
# b. The solver linking the report library (as written in a target).
set(saved_links "${LAYER_vlmfig_LINKS}")
list(APPEND LAYER_vlmfig_LINKS "$<LINK_ONLY:vlmfig_report>")
expect_error("solver linking vlmfig_report" "the solver library vlmfig links the tool library vlmfig_report")
set(LAYER_vlmfig_LINKS "${saved_links}")
# c. io linking plot, which links io.
set(saved_links "${LAYER_vlmfig_io_LINKS}")
list(APPEND LAYER_vlmfig_io_LINKS vlmfig_plot)
expect_error("io linking plot" "link cycle: vlmfig_io links vlmfig_plot")
set(LAYER_vlmfig_io_LINKS "${saved_links}")
# d. And the real layering passes (so a-c are the fixtures' doing).
check_layers(errors count)
if(errors)
  list(APPEND failures "the unmodified layering reports errors: ${errors}")
endif()
file(REMOVE_RECURSE ${SELF_TEST_DIR})
if(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "layers self test:\n  ${text}")
endif()
message(STATUS "layers self test: ok (a report include, a report link and an io-plot cycle are each reported)")
