// mocapblend: the command line. Subcommands arrive with the engine; --version and --help work now.
#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  if (argc >= 2 && (std::strcmp(argv[1], "--version") == 0)) {
    std::printf("mocapblend %s\n", MOCAPBLEND_VERSION);
    return 0;
  }
  std::printf("usage: mocapblend [--version] [--help]\n");
  return argc >= 2 && std::strcmp(argv[1], "--help") == 0 ? 0 : 1;
}
