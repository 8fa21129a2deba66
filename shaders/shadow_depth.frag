// Shadow pass: depth only (the depth test and polygon offset do the work).
void main() {
}
