# cmake -DBUILD_DIR=... -DWORK=... -P CheckDebianPackage.cmake: `cpack -G DEB` on the build
# folder; the package's file list must hold the programs, the shaders, the CMake and pkg-config
# files and the libraries under the project's name (no generic librender.a). It is then unpacked
# into a scratch root (dpkg -x: the real system is left alone), where penumbra-render renders the
# bundled scene, and every shared library the programs load must come from a package named in
# Depends, so apt brings all of them onto a clean machine.
cmake_minimum_required(VERSION 3.25) # IN_LIST
include("${CMAKE_CURRENT_LIST_DIR}/RunChecked.cmake") # run(COMMAND ... [EXPECT regex])

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
run(COMMAND cpack -G DEB --config "${BUILD_DIR}/CPackConfig.cmake" -B "${WORK}")
file(GLOB debs "${WORK}/penumbra_*.deb")
list(LENGTH debs count)
if(NOT count EQUAL 1)
    message(FATAL_ERROR "expected one penumbra_*.deb in ${WORK}, found ${count}:\n${output}")
endif()
set(deb "${debs}")

run(COMMAND dpkg-deb --contents "${deb}")
set(contents "${output}")
foreach(path ./usr/bin/penumbra-render ./usr/bin/penumbra-view ./usr/bin/penumbra-info
        ./usr/bin/penumbra-slurm
        ./usr/share/penumbra/shaders/phong.frag ./usr/share/penumbra/assets/demo/demo.gltf
        ./usr/lib/cmake/Penumbra/PenumbraConfig.cmake ./usr/include/penumbra/scenegraph/Scene.h
        ./usr/lib/pkgconfig/penumbra.pc ./usr/lib/pkgconfig/penumbra-scenegraph.pc
        ./usr/lib/libpenumbra-scenegraph.a ./usr/lib/libpenumbra-render.a
        ./usr/lib/libpenumbra-render-core.a ./usr/lib/libpenumbra-render-image.a
        ./usr/lib/libpenumbra-render-platform.a)
    string(FIND "${contents}" " ${path}\n" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "${deb} lacks ${path}:\n${contents}")
    endif()
endforeach()
string(REGEX MATCHALL "/lib/lib[^/\n]*\\.(a|so)[^/\n]*\n" libraries "${contents}")
foreach(library IN LISTS libraries)
    if(NOT library MATCHES "^/lib/libpenumbra-")
        message(FATAL_ERROR "${deb} installs a library without the project's name: ${library}")
    endif()
endforeach()

# The control fields as dpkg reads them: Depends comes from dpkg-shlibdeps (GLEW at least,
# which every renderer program uses).
run(COMMAND dpkg-deb --info "${deb}")
if(NOT output MATCHES "\n Depends: ([^\n]*)\n")
    message(FATAL_ERROR "${deb} has no Depends field:\n${output}")
endif()
set(depends "${CMAKE_MATCH_1}")
# The package names alone: "libc6 (>= 2.34), libglew2.2 (>= 2.0.0)" -> libc6;libglew2.2
string(REGEX REPLACE " *\\([^)]*\\)" "" depend_names "${depends}")
string(REGEX REPLACE " *[,|] *" ";" depend_names "${depend_names}")
if(NOT depend_names MATCHES "(^|;)libglew")
    message(FATAL_ERROR "${deb}: Depends has no libglew: '${depends}'")
endif()

# Unpacked into a scratch root, the programs run from there and find their data beside them.
set(root "${WORK}/root")
run(COMMAND dpkg-deb --extract "${deb}" "${root}")
run(COMMAND "${root}/usr/bin/penumbra-info" EXPECT "triangles: +3116\n")
set(image "${WORK}/from-package.png")
run(COMMAND "${root}/usr/bin/penumbra-render" --width 64 --height 36 -o "${image}"
    EXPECT "wrote ${image}")
file(READ "${image}" signature LIMIT 8 HEX)
if(NOT signature STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${image} is not a PNG file (starts ${signature})")
endif()
# The unpacked pkg-config file finds the unpacked headers.
set(ENV{PKG_CONFIG_PATH} "${root}/usr/lib/pkgconfig")
run(COMMAND pkg-config --variable=includedir penumbra)
string(STRIP "${output}" includedir)
if(NOT EXISTS "${includedir}/render/Renderer.h")
    message(FATAL_ERROR "the unpacked penumbra.pc's includedir '${includedir}' has no Renderer.h")
endif()

# Each library a program needs (its NEEDED entries) belongs to a package that Depends names;
# dpkg -S finds the package on this machine, which built the programs against those packages.
file(GLOB programs "${root}/usr/bin/*")
set(checked "")
foreach(program IN LISTS programs)
    file(READ "${program}" magic LIMIT 4 HEX)
    if(NOT magic STREQUAL "7f454c46") # a script (penumbra-slurm) loads no library itself
        continue()
    endif()
    run(COMMAND readelf --dynamic "${program}")
    string(REGEX MATCHALL "Shared library: \\[[^]\n]+\\]" needed "${output}")
    foreach(entry IN LISTS needed)
        string(REGEX REPLACE "Shared library: \\[(.*)\\]" "\\1" soname "${entry}")
        if(soname IN_LIST checked)
            continue()
        endif()
        list(APPEND checked "${soname}")
        # "libglew2.2:amd64: /usr/lib/x86_64-linux-gnu/libGLEW.so.2.2", one line per file
        run(COMMAND dpkg-query --search "*/${soname}")
        string(REGEX MATCHALL "[^\n]+: /" owners "${output}")
        string(REGEX REPLACE ": /|:[a-z0-9]+" "" owners "${owners}")
        string(REPLACE ", " ";" owners "${owners}")
        set(found FALSE)
        foreach(owner IN LISTS owners)
            if(owner IN_LIST depend_names)
                set(found TRUE)
            endif()
        endforeach()
        if(NOT found)
            message(FATAL_ERROR "${program} needs ${soname} (package ${owners}), which "
                "Depends does not name: '${depends}'")
        endif()
    endforeach()
endforeach()
list(LENGTH checked library_count)
message(STATUS "${deb}: programs, shaders, assets, CMake and pkg-config files, libpenumbra-*; "
    "unpacked, penumbra-render drew ${image}; the ${library_count} libraries the programs "
    "need all come from Depends: ${depends}")
