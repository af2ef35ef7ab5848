# The C and C++ libraries that cosim links from Debian's static archives (libNAME.a) instead
# of their shared objects: each shared library costs every start-up of the command its
# loading and the binding of its symbols (nettle's tables alone bind some 460 at start),
# while an archive brings in only the objects cosim uses, bound when it is linked
# (bench/README.md, cosim_bench_startup). Included by the top CMakeLists.txt and by the
# installed cosimConfig.cmake, so that a program using the package links the same archives.

# cosim_import_archive(TARGET FILE): TARGET, an imported static library of the archive FILE
# found on the system's library path; an input error when it is missing.
function(cosim_import_archive target file)
  if(TARGET ${target})
    return()
  endif()
  string(MAKE_C_IDENTIFIER "COSIM_ARCHIVE_${file}" path_variable)
  find_library(${path_variable} NAMES ${file} REQUIRED)
  add_library(${target} STATIC IMPORTED GLOBAL)
  set_target_properties(${target} PROPERTIES IMPORTED_LOCATION "${${path_variable}}")
endfunction()

# The scenario reader's (assembly, private); libyaml-cpp-dev ships it next to the .so.
cosim_import_archive(cosim_archive::yaml-cpp libyaml-cpp.a)
