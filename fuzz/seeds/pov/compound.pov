#declare A = array[2][2] { {1, 2}, {3, 4} }
#declare A[1][0] = 7;
#declare F = function(a, b) { a * b + select(a, -1, 1) }
#declare S = seed(3);
#macro M(X, optional Y) #declare X = X + 1; #end
#declare Q = 1; M(Q)
#default { finish { ambient 0.2 } }
camera { orthographic location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> rgb 1 spotlight point_at 0 radius 10 falloff 20 }
light_source { <0, 5, 0> rgb 0.5 area_light x, z, 2, 2 }
fog { rgbft <0.5, 0.5, 0.5, 0.2, 0.1> distance 10 }
sky_sphere { pigment { gradient y color_map { [0 rgb 0] [1 rgb <0.2, 0.4, 1>] } } }
difference {
  cylinder { -y, y, 1 }
  torus { 1, 0.25 pigment { rgb <1, 0, 0> } }
  box { <-0.5, -2, -0.5>, <0.5, 2, 0.5> inverse }
  pigment { onion color_map { [0 rgb 1] [0.5, 1 rgb 0 rgb <1, 1, 0>] } scale F(0.5, A[1][0]) }
  normal { gradient x, 0.5 scale rand(S) + 0.1 }
  finish { brilliance 2 specular 0.5 roughness 0.05 }
}
cone { <0, 0, 0>, 1, <0, 2, 0>, 0 clipped_by { plane { y, 1 } } }
