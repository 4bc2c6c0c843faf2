// Prints the keymap as the README's table of keys (scripts/keys-table.sh puts it there).
#include <cstdio>

#include "sandfall/keymap.h"

int main() {
  std::fputs(sandfall::game::KeymapMarkdown().c_str(), stdout);
  return 0;
}
