% (a 10 cm square at 50 mm/s, then a rapid back: trajan generate problems/puma560_gcode.yaml --gcode ...)
N10 G21 G90 G17 G94
N20 G0 X596.3 Y-150.05 Z-14.35   ; the start: where the arm is
N30 G1 X650 F3000                ; mm/min
N40 G91 Y100                     ; incremental from here
N50 X-100
N60 Y-100
N70 G90 X596.3 Y-150.05 Z-14.35 F6000
N80 G0 Z50
M30
