// The web module's entry point. It has nothing to do at start: the page calls the C API
// (capi/include/sandfall/sandfall.h), whose functions the module exports by name.
int main() {
  return 0;
}
