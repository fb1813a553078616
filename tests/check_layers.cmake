# The floors of the house (docs/architecture.md): which folder's files may include which. Run as
#   cmake -DSOURCE_DIR=<repo> -P check_layers.cmake
# (-DPARTIAL=ON: folders that do not exist are skipped, for the test's broken example tree.)
# Fails naming every file and include line that breaks a rule:
#  - a project include ("folder/...") must name a folder that the including folder may use;
#  - engine/ and haptics/ include no Qt or VTK header;
#  - third-party I/O libraries (assimp, OpenCV, GDCM, nanoflann, gmsh) are included only by the
#    .cpp files of engine/io, never by a header.

cmake_minimum_required(VERSION 3.25)

# Folder -> the project folders its files may include (itself included). The order is the floors',
# bottom first.
set(allowed_engine/document engine/document)
set(allowed_engine/anatomy engine/document engine/anatomy)
set(allowed_engine/fe engine/fe) # the FE core: Eigen alone
set(allowed_engine/geometry engine/document engine/anatomy engine/geometry)
set(allowed_engine/cases engine/document engine/anatomy engine/fe engine/cases)
set(allowed_engine/io engine/document engine/anatomy engine/geometry engine/io)
set(allowed_engine/project
    engine/document engine/anatomy engine/geometry engine/fe engine/cases engine/io engine/project)
set(allowed_haptics engine/document engine/anatomy engine/geometry engine/fe engine/cases haptics)
set(allowed_widgets
    engine/document engine/anatomy engine/geometry engine/fe engine/cases engine/io engine/project
    widgets)
set(allowed_app
    engine/document engine/anatomy engine/geometry engine/fe engine/cases engine/io engine/project
    haptics widgets app)
set(layers engine/document engine/anatomy engine/fe engine/geometry engine/cases engine/io
    engine/project haptics widgets app)

# What an include's first path parts name: "engine/fe/x.h" -> engine/fe, "widgets/x.h" -> widgets.
function(include_folder include out)
    if(include MATCHES "^engine/([a-z_]+)/")
        set(${out} "engine/${CMAKE_MATCH_1}" PARENT_SCOPE)
    elseif(include MATCHES "^([a-z_]+)/")
        set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
    else()
        set(${out} "" PARENT_SCOPE)
    endif()
endfunction()

set(violations "")
set(checked 0)
foreach(layer IN LISTS layers)
    file(GLOB_RECURSE files ${SOURCE_DIR}/${layer}/*.h ${SOURCE_DIR}/${layer}/*.hpp
         ${SOURCE_DIR}/${layer}/*.cpp)
    if(NOT IS_DIRECTORY ${SOURCE_DIR}/${layer} AND NOT PARTIAL)
        message(FATAL_ERROR "no folder ${SOURCE_DIR}/${layer}")
    endif()
    foreach(f IN LISTS files)
        math(EXPR checked "${checked} + 1")
        file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
        file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
        foreach(l IN LISTS lines)
            if(l MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\"")
                include_folder("${CMAKE_MATCH_1}" target)
                if(target AND target IN_LIST layers AND NOT target IN_LIST allowed_${layer})
                    string(APPEND violations "${rel}: ${l}  (${layer} may not include ${target})\n")
                endif()
                if(CMAKE_MATCH_1 MATCHES "^(tests)/")
                    string(APPEND violations "${rel}: ${l}  (no product code includes tests/)\n")
                endif()
            endif()
            if(layer MATCHES "^(engine/|haptics)"
               AND l MATCHES "^[ \t]*#[ \t]*include[ \t]*[<\"](Q[A-Za-z]|Qt|vtk|QVTK)")
                string(APPEND violations "${rel}: ${l}  (no Qt or VTK in ${layer})\n")
            endif()
            if(l MATCHES "^[ \t]*#[ \t]*include[ \t]*<(assimp/|opencv2/|gdcm|nanoflann|gmsh)")
                if(NOT (layer STREQUAL "engine/io" AND f MATCHES "\\.cpp$"))
                    string(APPEND violations
                           "${rel}: ${l}  (third-party I/O libraries only in engine/io/*.cpp)\n")
                endif()
            endif()
        endforeach()
    endforeach()
endforeach()

if(violations)
    # One line per broken rule, as written (a FATAL_ERROR message would be re-wrapped).
    string(REPLACE "\n" ";" broken "${violations}")
    foreach(v IN LISTS broken)
        if(v)
            message(STATUS "broken: ${v}")
        endif()
    endforeach()
    message(FATAL_ERROR "layering rules broken (docs/architecture.md), listed above")
endif()
message(STATUS "layering ok: ${checked} files of ${layers} follow the floors")
