find_package(doctest CONFIG REQUIRED)
include(doctest)
