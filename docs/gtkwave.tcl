# GTKWave script for docs/gtkwave.png: the centroid of thesis region 1 (5.2.1), registered
# after 104 clock cycles (thesis 5.3), with the same signals from either dump of the run:
#   the model's:  normal-rtl trace --region 1 --vcd model_region1.vcd
#   GHDL's:       ./tb_normal_estimation -gFIRST=0 -gLAST=0 --vcd=ghdl_region1.vcd
# Run with: gtkwave -S docs/gtkwave.tcl FILE.vcd (docs/gtkwave.sh does both). STATE is a
# number in both; the translate file hdl/gen/ne1_states.txt shows the state's name.
set here [file dirname [file normalize [info script]]]
set states [file join [file dirname $here] hdl gen ne1_states.txt]

# Each signal as the model names it (GTKWave adds the bit range to a vector's name), and
# as GHDL names it: the generated VHDL's instance under the bench's first vector.
set vhdl tb_normal_estimation.vectors(0).ne1
set signals [list \
    NE1.STATE              {[6:0]} $vhdl.controller.state\[6:0\] \
    NE1.centroid.OP1_CNT   {[2:0]} $vhdl.datapath.op1_cnt_q\[2:0\] \
    NE1.centroid.EN_ADDER1 {}      $vhdl.datapath.en_adder1 \
    NE1.centroid.XC1       {[31:0]} $vhdl.datapath.xc1_q\[31:0\] \
    NE1.centroid.LOAD_XC   {}      $vhdl.datapath.load_xc \
    NE1.centroid.XC        {[31:0]} $vhdl.datapath.xc_q\[31:0\] \
]
# The model's dump has a top scope NE1; GHDL's has the bench's.
set model 0
for {set i 0} {$i < [gtkwave::getNumFacs]} {incr i} {
    if {[string match NE1.* [gtkwave::getFacName $i]]} {
        set model 1
        break
    }
}
set names {}
set shown {}
foreach {m range g} $signals {
    lappend names [expr {$model ? $m : $g}]
    lappend shown [expr {$model ? "$m$range" : $g}]
}
gtkwave::addSignalsFromList $names
gtkwave::/Edit/UnHighlight_All
gtkwave::highlightSignalsFromList [lrange $shown 1 1]
gtkwave::/Edit/Data_Format/Decimal
gtkwave::/Edit/UnHighlight_All
gtkwave::highlightSignalsFromList [lrange $shown 0 0]
gtkwave::/Edit/Data_Format/Hex
set filter [gtkwave::setCurrentTranslateFile $states]
gtkwave::installFileFilter $filter
gtkwave::/Edit/UnHighlight_All
# 0 to 600 ns: the nine additions (C_FETCH, C_ADD, C_ACC), the multiplication by 1/9 and
# XC registered at 520 ns = 104 cycles of 5 ns.
gtkwave::setZoomRangeTimes 0ns 600ns
gtkwave::setMarker 520ns
