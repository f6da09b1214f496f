MeshVersionFormatted 2
Dimension 2
SolAtVertices
9
1 1
0.05
1
1
1
1
1
1
1
2
End
