# Consumer tests (filled in by the packaging work): a project that uses rogue through
# find_package(rogue) after install, and one through add_subdirectory.
