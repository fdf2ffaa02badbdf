% (a 10 cm line on the table top at Z = -14.35 mm, 1 cm per block, 30 mm/s: problems/puma560_table.yaml)
N10 G21 G90 G17 G94
N20 G0 X596.3 Y-150.05 Z-14.35   ; the start: the tool touches the table
N30 G1 X606.3 F1800              ; mm/min
N40 X616.3
N50 X626.3
N60 X636.3
N70 X646.3
N80 X656.3
N90 X666.3
N100 X676.3
N110 X686.3
N120 X696.3
M30
