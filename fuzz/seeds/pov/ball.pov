// A white ball right of centre, lit from the right, over a grey floor.
#declare White = rgb 1;
camera { location <0, 0, -5> look_at <0, 0, 0> angle 40 right x*4/3 up y }
light_source { <10, 0, -5> color White }
#declare Ball = sphere { <1.2, 0, 0>, 1 }
object { Ball pigment { color White } finish { ambient 0.05 diffuse 0.9 phong 0.5 reflection 0.2 } }
plane { y, -1 pigment { rgb 0.5 } }
box { <-2, -1, 0>, <-1, 0.5, 1> rotate <0, 30, 0> translate <0, 0, 1> pigment { rgbf <1, 0.2, 0.2, 0.3> } }
background { color rgb <0.1, 0.2, 0.8> }
