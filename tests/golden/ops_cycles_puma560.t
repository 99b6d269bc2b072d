$ tsim ops --robot configs/robots/puma560.json --cycles | tail -n 27
Rddot_i                    1653      490      955     1519     1568     1569     1207
p_i                         376        0      150      351      153        0        0
dp_i                        226        0      150      226        0        0        0
pddot_i                     369        0      219      332      154        0        0
call, loop                   22       22       22       22       22       22       22
[FPU arithmetic]           4328     1532     2642     4004     3674     3530     2720
[FPU loads and stores]     1152      192      586     1067      964      891      610
[integer]                  1180      172      542     1045      927      837      553
[control]                    22       22       22       22       22       22       22
[overlapped with FPU]      -530      -62     -222     -491     -447     -399     -244
total cycles               6152     1856     3570     5647     5140     4881     3661
total us                  307.6     92.8    178.5    282.4    257.0    244.1    183.1

B_i                     general   link 1   link 2   link 3   link 4   link 5   link 6
b                            23        0        0        0        0        0        0
e                           480        0      440      479      257      146      218
D                          2681      930     2467     2362     1308      832      446
c                           451      223      388      288       86        0        0
tau                         983      427      696      917      685      458      218
call, loop                   22       22       22       22       22       22       22
[FPU arithmetic]           2784      942     2394     2424     1374      828      498
[FPU loads and stores]      858      299      741      751      455      282      183
[integer]                   976      339      856      871      507      326      201
[control]                    22       22       22       22       22       22       22
[overlapped with FPU]      -430     -142     -381     -386     -221     -143      -79
total cycles               4210     1460     3632     3682     2137     1315      825
total us                  210.5     73.0    181.6    184.1    106.8     65.8     41.2
