# GTKWave script for docs/gtkwave.png: the centroid of thesis region 1 (5.2.1), registered
# after 104 clock cycles (thesis 5.3), in the VCD written by
#   normal-rtl trace --region 1 --vcd region1.vcd
# Run with: gtkwave -S docs/gtkwave.tcl region1.vcd
set signals [list \
    NE1.STATE \
    NE1.centroid.OP1_CNT \
    NE1.centroid.EN_ADDER1 \
    NE1.centroid.XC1 \
    NE1.centroid.LOAD_XC \
    NE1.centroid.XC \
    NE1.output.NX \
    NE1.output.NY \
    NE1.output.NZ \
]
gtkwave::addSignalsFromList $signals
gtkwave::highlightSignalsFromList [list {NE1.centroid.OP1_CNT[2:0]}]
gtkwave::/Edit/Data_Format/Decimal
gtkwave::/Edit/UnHighlight_All
# 0 to 600 ns: the nine additions (C_FETCH, C_ADD, C_ACC), the multiplication by 1/9 and
# XC registered at 520 ns = 104 cycles of 5 ns.
gtkwave::setZoomRangeTimes 0 600
gtkwave::setMarker 520
