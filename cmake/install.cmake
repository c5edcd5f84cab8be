# What `cmake --install` puts where, the CMake package and pkg-config file of the FACT core,
# and the Debian package (CPack). The layout under the prefix:
#   bin/factstudio                     lib/factstudio/*.so (its modules, found from bin/)
#   <libdir>/libfact.{a,so}            include/factstudio/fact/*.h
#   <libdir>/cmake/FactStudio/         <libdir>/pkgconfig/factstudio.pc
#   share/factstudio/viewer.js         share/factstudio/examples/{scenes,assets}
#   share/factstudio/factstudio-live.js (built with Emscripten only)
#   lib/python3/dist-packages/factstudio/   the Python package (built with pybind11 only)
#   share/man/man1/factstudio.1        bash and zsh completion
#   share/doc/factstudio/              README, LICENSE, CHANGELOG, docs/
include(CMakePackageConfigHelpers)

set(FACT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/FactStudio)
install(TARGETS factstudio_fact_shared factstudio_fact_static EXPORT FactStudioTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/factstudio)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/fact/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/factstudio/fact
        COMPONENT library FILES_MATCHING PATTERN "*.h")
install(EXPORT FactStudioTargets NAMESPACE FactStudio:: DESTINATION ${FACT_CMAKE_DIR} COMPONENT library)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/FactStudioConfig.cmake.in ${PROJECT_BINARY_DIR}/FactStudioConfig.cmake
                              INSTALL_DESTINATION ${FACT_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/FactStudioConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/FactStudioConfig.cmake ${PROJECT_BINARY_DIR}/FactStudioConfigVersion.cmake
        DESTINATION ${FACT_CMAKE_DIR} COMPONENT library)
file(RELATIVE_PATH FACT_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" FACT_PC_TO_PREFIX "${FACT_PC_TO_PREFIX}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/factstudio.pc.in ${PROJECT_BINARY_DIR}/factstudio.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/factstudio.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT library)
# Debian's documentation files too: copyright (the licence, machine-readable) and the
# compressed Debian changelog.
set(FACT_DEBIAN_CHANGELOG ${PROJECT_BINARY_DIR}/share/doc/changelog.gz)
add_custom_command(OUTPUT ${FACT_DEBIAN_CHANGELOG}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/share/doc
                   COMMAND gzip -9n -c ${CMAKE_CURRENT_LIST_DIR}/debian/changelog > ${FACT_DEBIAN_CHANGELOG}
                   DEPENDS ${CMAKE_CURRENT_LIST_DIR}/debian/changelog)
add_custom_target(factstudio_changelog ALL DEPENDS ${FACT_DEBIAN_CHANGELOG})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CHANGELOG.md
              ${CMAKE_CURRENT_LIST_DIR}/debian/copyright ${FACT_DEBIAN_CHANGELOG}
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(FACT_BUILD_APP)
  install(TARGETS factstudio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # Fixed at lib/factstudio (not the multiarch libdir): the program finds them from its bin/.
  install(TARGETS factstudio_embree factstudio_assimp LIBRARY DESTINATION lib/factstudio)
  install(FILES ${PROJECT_BINARY_DIR}/share/factstudio/viewer.js DESTINATION ${CMAKE_INSTALL_DATADIR}/factstudio)
  if(TARGET factstudio_live)
    install(FILES ${PROJECT_BINARY_DIR}/share/factstudio/factstudio-live.js DESTINATION ${CMAKE_INSTALL_DATADIR}/factstudio)
  endif()
  if(TARGET factstudio_python)
    # Where Debian's python3 finds packages under a prefix (setup.sh adds the user's to its path).
    install(TARGETS factstudio_python LIBRARY DESTINATION lib/python3/dist-packages/factstudio)
    install(FILES ${PROJECT_SOURCE_DIR}/python/factstudio/__init__.py ${PROJECT_SOURCE_DIR}/python/factstudio/__init__.pyi
                  ${PROJECT_SOURCE_DIR}/python/factstudio/py.typed DESTINATION lib/python3/dist-packages/factstudio)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/factstudio/examples/python)
  endif()
  install(FILES ${PROJECT_BINARY_DIR}/share/man/man1/factstudio.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES ${PROJECT_BINARY_DIR}/share/completion/factstudio DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
  install(FILES ${PROJECT_BINARY_DIR}/share/completion/_factstudio DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/factstudio/examples/scenes)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/factstudio/examples/assets
          PATTERN "build.sh" EXCLUDE)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
endif()

# The Debian package: `cpack -G DEB` in the build folder.
set(CPACK_PACKAGE_NAME factstudio)
set(CPACK_PACKAGE_VENDOR "FACT Studio")
set(CPACK_PACKAGE_CONTACT "FACT Studio maintainers <maintainers@factstudio.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "design studio for soft parallel robots (FACT analysis)")
set(CPACK_PACKAGE_DESCRIPTION "FACT Studio analyses and designs soft parallel robots made of active
constraints: the freedom and constraint topology (FACT) analysis, synthesis of
topologies from desired motions, a large-deflection rod model of every leg, and
paper-quality figures, animations and glTF models rendered headless.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The dependencies are the Debian packages of the libraries it links (dpkg-shlibdeps), the
# module libraries included, and the programs it runs.
# OSMesa is opened at run time and the labels' font is read, so neither is found by
# dpkg-shlibdeps. libfact gets a shlibs file and the ldconfig trigger.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, fonts-dejavu-core")
if(TARGET factstudio_python)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", ${FACT_PYTHON_DEPENDS}")
endif()
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_LIST_DIR}/debian/triggers)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, librsvg2-bin, python3-numpy")  # videos; PDF figures; import factstudio
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev")
include(CPack)
