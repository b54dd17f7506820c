// The layer check's program (core/CMakeLists.txt): it does nothing. What matters is its link — one module's whole
// archive plus only that module's declared dependencies — which fails on any reference outside them.
int main() { return 0; }
