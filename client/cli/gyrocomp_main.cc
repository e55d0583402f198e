// gyrocomp: the command-line tool for people at a bench.
int main() { return 0; }
