// The command-line front end: registers every command and maps errors to exit statuses
// (0 success, 1 error or failed check, 2 usage error). Errors print "sightline: error: <what>".
#pragma once

namespace sightline::app {

int run_cli(int argc, char** argv);

}  // namespace sightline::app
