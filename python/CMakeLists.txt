# The Python package `factstudio` (pybind11, Debian's pybind11-dev): python/factstudio/ (the
# package, its type stubs) with the compiled core factstudio/_core*.so, assembled in
# build/python/ so that PYTHONPATH=build/python imports it from the build tree. Built for
# Debian's /usr/bin/python3 unless Python_EXECUTABLE names another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: the Python package factstudio is not built")
  return()
endif()
set(FACT_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/factstudio)
pybind11_add_module(factstudio_python MODULE NO_EXTRAS factstudio_module.cpp)
set_target_properties(factstudio_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${FACT_PYTHON_PACKAGE})
target_link_libraries(factstudio_python PRIVATE factstudio_app)
set(FACT_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(f ${FACT_PYTHON_FILES})
  configure_file(factstudio/${f} ${FACT_PYTHON_PACKAGE}/${f} COPYONLY)
endforeach()
set(FACT_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
# The extension is built for one minor version of Python: the .deb depends on it.
math(EXPR next_minor "${Python_VERSION_MINOR} + 1")
set(FACT_PYTHON_DEPENDS "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}~), python3 (<< ${Python_VERSION_MAJOR}.${next_minor})" PARENT_SCOPE)
# The static libraries the module links are made position-independent, as a shared object needs.
foreach(t factstudio_app factstudio_render factstudio_geometry)
  set_property(TARGET ${t} PROPERTY POSITION_INDEPENDENT_CODE ON)
endforeach()
