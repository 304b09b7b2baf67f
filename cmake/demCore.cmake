# Imported targets 'demCore', 'triaxialLab' and 'porePressure': the
# libdemCore.so, libtriaxialLab.so and libporePressure.so that wmake built
# (./Allwmake). CMake never recompiles these libraries; it only links them.
# Needs the environment of etc/bashrc (PORODEM_DIR, PORODEM_LIBBIN).

foreach(var PORODEM_DIR PORODEM_LIBBIN)
    if(NOT DEFINED ENV{${var}})
        message(FATAL_ERROR "${var} not set: source etc/bashrc first")
    endif()
endforeach()

set(PORODEM_LIBBIN "$ENV{PORODEM_LIBBIN}")
set(DEMCORE_LIBRARY "${PORODEM_LIBBIN}/libdemCore.so")
if(NOT EXISTS "${DEMCORE_LIBRARY}")
    message(FATAL_ERROR "${DEMCORE_LIBRARY} not found: run ./Allwmake first")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(demCore SHARED IMPORTED)
set_target_properties(demCore PROPERTIES
    IMPORTED_LOCATION "${DEMCORE_LIBRARY}"
    IMPORTED_NO_SONAME TRUE     # wmake sets no soname: link by full path
    INTERFACE_INCLUDE_DIRECTORIES "$ENV{PORODEM_DIR}/src")
# Eigen's imported include dir is a SYSTEM include (no warnings from it)
target_link_libraries(demCore INTERFACE Eigen3::Eigen)

# The paper-mode pore-pressure coupling (src/porePressure), on libdemCore only
set(POREPRESSURE_LIBRARY "${PORODEM_LIBBIN}/libporePressure.so")
if(NOT EXISTS "${POREPRESSURE_LIBRARY}")
    message(FATAL_ERROR "${POREPRESSURE_LIBRARY} not found: run ./Allwmake first")
endif()

add_library(porePressure SHARED IMPORTED)
set_target_properties(porePressure PROPERTIES
    IMPORTED_LOCATION "${POREPRESSURE_LIBRARY}"
    IMPORTED_NO_SONAME TRUE)
target_link_libraries(porePressure INTERFACE demCore)

# The triaxial laboratory (src/laboratory), built on libdemCore and
# libporePressure (couplingModel measurementSphere)
set(TRIAXIALLAB_LIBRARY "${PORODEM_LIBBIN}/libtriaxialLab.so")
if(NOT EXISTS "${TRIAXIALLAB_LIBRARY}")
    message(FATAL_ERROR "${TRIAXIALLAB_LIBRARY} not found: run ./Allwmake first")
endif()

add_library(triaxialLab SHARED IMPORTED)
set_target_properties(triaxialLab PROPERTIES
    IMPORTED_LOCATION "${TRIAXIALLAB_LIBRARY}"
    IMPORTED_NO_SONAME TRUE)
target_link_libraries(triaxialLab INTERFACE porePressure demCore)

# Executables find the libraries without LD_LIBRARY_PATH
set(CMAKE_BUILD_RPATH "${PORODEM_LIBBIN}")
