// sightline: thin entry point; every command lives in app/*_command.cpp.
#include "app/cli.hpp"

int main(int argc, char** argv) { return sightline::app::run_cli(argc, argv); }
