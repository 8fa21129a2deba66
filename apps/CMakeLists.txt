# Thin programs built from the libraries. Each lives in its own folder.
foreach(app info render view bench)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${app}/CMakeLists.txt")
        add_subdirectory(${app})
    endif()
endforeach()
