MeshVersionFormatted 2
Dimension 2
# m11 m12 m22 per vertex
SolAtVertices
9
1 3
10000 0 1
1 0 1
1 0 1
1 0 1
4 1 4
1 0 1
1 0 1
1 0 1
0.25 0 0.25
End
