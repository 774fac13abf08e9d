# Finds Debian's LIGGGHTS 3.8 (libliggghts-dev) and defines LIGGGHTS::LIGGGHTS.
# Override with -DLIGGGHTS_INCLUDE_DIR=... -DLIGGGHTS_LIBRARY=...
find_path(LIGGGHTS_INCLUDE_DIR NAMES lammps.h fix_wall_gran.h PATH_SUFFIXES liggghts
          DOC "directory holding LIGGGHTS' lammps.h")
find_library(LIGGGHTS_LIBRARY NAMES liggghts DOC "libliggghts.so")
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LIGGGHTS REQUIRED_VARS LIGGGHTS_LIBRARY LIGGGHTS_INCLUDE_DIR)
if(LIGGGHTS_FOUND AND NOT TARGET LIGGGHTS::LIGGGHTS)
  add_library(LIGGGHTS::LIGGGHTS UNKNOWN IMPORTED)
  set_target_properties(LIGGGHTS::LIGGGHTS PROPERTIES
    IMPORTED_LOCATION "${LIGGGHTS_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LIGGGHTS_INCLUDE_DIR}")
endif()
