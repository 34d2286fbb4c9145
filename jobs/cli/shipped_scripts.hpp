// The Python scripts benthic ships (jobs/*.py) and the interpreter that runs them. The scripts
// are found relative to the running executable — <prefix>/bin/benthic finds
// <prefix>/share/benthic/scripts, the build tree's jobs/benthic the copy CMake keeps in
// <build>/share/benthic/scripts — never through the source tree, so an installed benthic works
// after the source and build trees are gone.
#pragma once

#include <filesystem>
#include <string>

namespace benthic {

// The directory of the shipped scripts; std::runtime_error naming the places looked in when it
// is missing (a binary copied away from its installation).
std::filesystem::path scripts_directory();

// The interpreter for the plotting and drawing scripts: $BENTHIC_PYTHON when set, else the
// first python3 on PATH that has h5py and matplotlib, else /usr/bin/python3 when it has them;
// std::runtime_error naming every interpreter tried and the modules each lacks otherwise.
std::string python_interpreter();

// "'<python>' '<scripts>/<script>'": the start of a shell command line that runs a shipped
// script (its arguments follow).
std::string python_script_command(const std::string& script);

}  // namespace benthic
