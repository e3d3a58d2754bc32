// Default options for the AddressSanitizer + UBSan copy of the test suite (tests/asan/README.md).
// The sanitizer runtimes call these weak hooks before main; an option set in ASAN_OPTIONS or
// UBSAN_OPTIONS overrides the value here.

extern "C" {

// halt_on_error: the first report ends the process with a non-zero exit, failing the CTest test.
// detect_leaks: LeakSanitizer runs at exit (it works in this container and under CTest).
// check_initialization_order: static-initialization-order bugs across translation units.
// detect_stack_use_after_return stays off: it made the photon tests 3.5x slower here.
const char* __asan_default_options() {
  return "halt_on_error=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1:"
         "print_stacktrace=1";
}

// UBSan is built with -fno-sanitize-recover=undefined, so any report aborts; print_stacktrace
// says where.
const char* __ubsan_default_options() {
  return "halt_on_error=1:print_stacktrace=1";
}

}  // extern "C"
