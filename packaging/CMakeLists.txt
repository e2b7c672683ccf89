# What `cmake --install` puts where, and the Debian package CPack makes of it (packaging/README.md).
# Everything is relative to the prefix: the programs find their data from their own location
# (<bin>/../share/magbench), so the tree works wherever it is unpacked.
include(GNUInstallDirs)

set(MAGBENCH_APP_ID org.magbench.MagBench)
set(pkg_src ${CMAKE_CURRENT_SOURCE_DIR})
set(pkg_out ${CMAKE_CURRENT_BINARY_DIR})
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

find_program(MAGBENCH_RSVG_CONVERT rsvg-convert REQUIRED)   # librsvg2-bin
find_program(MAGBENCH_GZIP gzip REQUIRED)

# The Debian changelog's newest entry must be this version.
file(STRINGS ${pkg_src}/changelog changelog_head LIMIT_COUNT 1)
if(NOT changelog_head MATCHES "^magbench \\(${PROJECT_VERSION}\\) ")
    message(FATAL_ERROR "packaging/changelog starts with \"${changelog_head}\": add an entry for "
        "${PROJECT_VERSION}")
endif()

# The programs, and the data they read at run time. Linked with bindnow as well as relro, as
# Debian's hardening has it (lintian: hardening-no-bindnow).
target_link_options(magbench PRIVATE LINKER:-z,now)
target_link_options(magbench-cli PRIVATE LINKER:-z,now)
install(TARGETS magbench magbench-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/resources/wmm/wmm2025.wmm
              ${PROJECT_SOURCE_DIR}/resources/wmm/wmm2025.wmm.cof
    DESTINATION ${CMAKE_INSTALL_DATADIR}/magbench/wmm)
install(FILES ${PROJECT_SOURCE_DIR}/resources/params/paper.json
    DESTINATION ${CMAKE_INSTALL_DATADIR}/magbench/params)

# The desktop's view of it: menu entry, software-centre metadata, icons.
install(FILES ${pkg_src}/${MAGBENCH_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${pkg_src}/${MAGBENCH_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${pkg_src}/${MAGBENCH_APP_ID}.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
set(generated)
foreach(size 16 22 24 32 48 64 128 256)
    set(png ${pkg_out}/icons/${size}x${size}/${MAGBENCH_APP_ID}.png)
    add_custom_command(OUTPUT ${png}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${pkg_out}/icons/${size}x${size}
        COMMAND ${MAGBENCH_RSVG_CONVERT} --width=${size} --height=${size} --format=png
                --output=${png} ${pkg_src}/${MAGBENCH_APP_ID}.svg
        DEPENDS ${pkg_src}/${MAGBENCH_APP_ID}.svg
        COMMENT "Rendering the ${size} px icon" VERBATIM)
    install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
    list(APPEND generated ${png})
endforeach()

# gzip -9n (no name, no time stamp: the same bytes on every build), as Debian wants them.
function(magbench_gzip source target)
    get_filename_component(dir ${target} DIRECTORY)
    string(REGEX REPLACE "\\.gz$" "" plain ${target})
    add_custom_command(OUTPUT ${target}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
        COMMAND ${CMAKE_COMMAND} -E copy ${source} ${plain}
        COMMAND ${MAGBENCH_GZIP} -9nf ${plain}
        DEPENDS ${source} VERBATIM)
endfunction()
foreach(page magbench.1 magbench-cli.1)
    magbench_gzip(${pkg_src}/${page} ${pkg_out}/man/${page}.gz)
    install(FILES ${pkg_out}/man/${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
    list(APPEND generated ${pkg_out}/man/${page}.gz)
endforeach()
magbench_gzip(${pkg_src}/changelog ${pkg_out}/doc/changelog.gz)
list(APPEND generated ${pkg_out}/doc/changelog.gz)
install(FILES ${pkg_out}/doc/changelog.gz ${pkg_src}/copyright
    DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/magbench)

add_custom_target(magbench_packaging_files ALL DEPENDS ${generated})

include(${pkg_src}/CPackDeb.cmake)
