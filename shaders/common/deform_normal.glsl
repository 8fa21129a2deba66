// The normal transform of a per-vertex matrix: its cofactor matrix, which is the inverse
// transpose times the determinant (the caller normalises), with the determinant's sign so a
// mirroring matrix keeps normals outward. No division: a degenerate matrix gives zero.
mat3 cofactorNormalMatrix(mat3 m) {
    mat3 c = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
    return dot(m[0], c[0]) < 0.0 ? -c : c;
}
