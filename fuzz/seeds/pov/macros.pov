#declare C = 0;
#macro Ring(N, R)
  #local I = 0;
  #while (I < N)
    sphere { <R * cos(2 * pi * I / N), 0, R * sin(2 * pi * I / N)>, 0.2 pigment { color rgb <I / N, 0.5, 1 - I / N> } }
    #local I = I + 1;
  #end
#end
#for (K, 1, 3)
  #if (mod(K, 2) = 0) Ring(K * 4, K) #else #declare C = C + 1; #end
#end
#switch (C)
  #case (2) triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } #break
  #range (3, 5) disc { <0, 0, 0>, y, 2 } #break
  #else #debug "other\n"
#end
camera { location <0, 5, -8> look_at 0 }
light_source { <0, 10, -10>, rgb <1, 1, 0.9> }
