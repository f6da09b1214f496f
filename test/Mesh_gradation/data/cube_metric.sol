MeshVersionFormatted 2
Dimension 3
# m11 m12 m22 m13 m23 m33 per vertex
SolAtVertices
8
1 3
10000 0 1 0 0 1
1 0 1 0 0 1
1 0 1 0 0 1
1 0 1 0 0 1
1 0 1 0 0 1
1 0 1 0 0 1
1 0 1 0 0 1
1 0.5 2 0.1 0.2 3
End
