add_subdirectory(ohprl)
