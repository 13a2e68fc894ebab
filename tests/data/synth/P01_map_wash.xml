<?xml version='1.0' encoding='UTF-8'?>
<bank kind="speaker" participant="P01" study="demo" map="thesis20" fps="30" units="lip-relative" mode="orthogonal" markers="17" method="dtw-medoid" min_seen_fraction="0.800000" participants="P01">
  <unit from="0" to="6" method="dtw-medoid" frames="17" instances="2" used="2" representative="v02_woth_1">
    <instance participant="P01" take="v02_woth" k="1" source_start="0" source_end="16" file="results/P01/vtu/0-6/v02_woth_1.xml" seen_fraction="0.927336" used="true" dtw_cost="0.033274"/>
    <instance participant="P01" take="w_wash_1" k="1" source_start="0" source_end="16" file="results/P01/vtu/0-6/w_wash_1_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.033274"/>
    <frame id="0">
      <marker id="1" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="2" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="3" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="4" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="5" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="6" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="7" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="8" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="9" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="10" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="13" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="14" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="15" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="16" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="17" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
    </frame>
    <frame id="1">
      <marker id="1" x="0.000160" y="-0.000196" z="-0.000130" status="seen"/>
      <marker id="2" x="0.000227" y="-0.001529" z="0.000011" status="filled"/>
      <marker id="3" x="0.000140" y="0.000415" z="-0.000321" status="filled"/>
      <marker id="4" x="0.000072" y="-0.000398" z="0.000011" status="filled"/>
      <marker id="5" x="-0.000610" y="0.000392" z="-0.000321" status="filled"/>
      <marker id="6" x="-0.000097" y="0.000263" z="-0.000170" status="filled"/>
      <marker id="7" x="-0.000130" y="-0.000073" z="-0.115905" status="seen"/>
      <marker id="8" x="-0.000039" y="0.000774" z="-0.000170" status="filled"/>
      <marker id="9" x="0.000132" y="-0.000820" z="0.024113" status="seen"/>
      <marker id="10" x="-0.000157" y="0.000793" z="-0.000497" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.000011" y="-0.001433" z="-0.000499" status="filled"/>
      <marker id="13" x="0.000184" y="-0.000309" z="-0.000194" status="seen"/>
      <marker id="14" x="-0.000349" y="-0.000665" z="-0.000341" status="seen"/>
      <marker id="15" x="-0.000058" y="0.000702" z="-0.000392" status="seen"/>
      <marker id="16" x="-0.000118" y="0.000722" z="-0.000533" status="seen"/>
      <marker id="17" x="-0.000096" y="-0.000402" z="0.000000" status="seen"/>
    </frame>
    <frame id="2">
      <marker id="1" x="-0.000136" y="-0.000786" z="-0.000646" status="seen"/>
      <marker id="2" x="0.000411" y="-0.002283" z="0.000675" status="filled"/>
      <marker id="3" x="0.000233" y="0.000415" z="0.000692" status="filled"/>
      <marker id="4" x="-0.000107" y="-0.000607" z="0.000676" status="filled"/>
      <marker id="5" x="-0.000337" y="0.000304" z="0.000694" status="filled"/>
      <marker id="6" x="0.000000" y="0.000259" z="0.000891" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000275" y="-0.000479" z="0.000891" status="filled"/>
      <marker id="9" x="0.000240" y="0.000058" z="-0.080485" status="seen"/>
      <marker id="10" x="-0.000045" y="-0.000454" z="-0.000190" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.000091" y="-0.000280" z="-0.000190" status="filled"/>
      <marker id="13" x="-0.000021" y="0.000113" z="-0.000928" status="seen"/>
      <marker id="14" x="-0.000083" y="-0.001204" z="0.001630" status="seen"/>
      <marker id="15" x="-0.000198" y="0.000543" z="-0.001351" status="seen"/>
      <marker id="16" x="-0.000246" y="0.000245" z="0.000005" status="seen"/>
      <marker id="17" x="-0.000218" y="-0.000767" z="0.000000" status="seen"/>
    </frame>
    <frame id="3">
      <marker id="1" x="0.000227" y="-0.000130" z="-0.000454" status="seen"/>
      <marker id="2" x="0.000273" y="-0.002996" z="-0.000030" status="filled"/>
      <marker id="3" x="0.000140" y="0.000415" z="0.000296" status="filled"/>
      <marker id="4" x="0.000116" y="-0.000596" z="-0.000030" status="filled"/>
      <marker id="5" x="0.000062" y="0.000113" z="0.000296" status="filled"/>
      <marker id="6" x="0.000522" y="0.000259" z="0.000838" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000294" y="-0.000325" z="0.000838" status="filled"/>
      <marker id="9" x="0.000121" y="-0.000684" z="-0.080950" status="seen"/>
      <marker id="10" x="0.000034" y="0.000154" z="-0.000236" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000094" y="-0.000951" z="-0.000236" status="filled"/>
      <marker id="13" x="0.000202" y="0.000841" z="-0.000314" status="seen"/>
      <marker id="14" x="0.000087" y="-0.000786" z="0.001213" status="seen"/>
      <marker id="15" x="-0.000188" y="0.000423" z="-0.000467" status="seen"/>
      <marker id="16" x="-0.000261" y="0.000245" z="-0.000331" status="seen"/>
      <marker id="17" x="-0.000096" y="-0.000402" z="0.000000" status="seen"/>
    </frame>
    <frame id="4">
      <marker id="1" x="0.001128" y="0.000338" z="0.002997" status="seen"/>
      <marker id="2" x="0.000584" y="-0.002419" z="0.002251" status="filled"/>
      <marker id="3" x="0.000740" y="0.001504" z="0.001661" status="filled"/>
      <marker id="4" x="0.000581" y="-0.000440" z="0.002252" status="filled"/>
      <marker id="5" x="0.000480" y="0.000020" z="0.001663" status="filled"/>
      <marker id="6" x="0.000581" y="0.000377" z="0.002093" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000003" y="0.000273" z="0.002093" status="filled"/>
      <marker id="9" x="0.000283" y="0.000460" z="-0.078127" status="seen"/>
      <marker id="10" x="-0.000000" y="-0.000295" z="0.002506" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.000388" y="-0.000464" z="0.002506" status="filled"/>
      <marker id="13" x="-0.000575" y="0.000057" z="0.001809" status="seen"/>
      <marker id="14" x="-0.001014" y="0.000466" z="0.003994" status="seen"/>
      <marker id="15" x="-0.001060" y="0.000941" z="0.004127" status="seen"/>
      <marker id="16" x="-0.001370" y="-0.000490" z="0.004364" status="seen"/>
      <marker id="17" x="0.000000" y="0.000000" z="0.000792" status="seen"/>
    </frame>
    <frame id="5">
      <marker id="1" x="0.014191" y="-0.001028" z="0.039745" status="seen"/>
      <marker id="2" x="0.009650" y="0.001349" z="0.034727" status="filled"/>
      <marker id="3" x="0.010035" y="-0.000077" z="0.034281" status="filled"/>
      <marker id="4" x="0.005778" y="0.002764" z="0.034727" status="filled"/>
      <marker id="5" x="0.005516" y="-0.000343" z="0.034283" status="filled"/>
      <marker id="6" x="0.003315" y="0.004388" z="0.031646" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000376" y="0.003973" z="0.031646" status="filled"/>
      <marker id="9" x="0.000527" y="-0.002743" z="-0.049279" status="seen"/>
      <marker id="10" x="-0.002761" y="0.003333" z="0.035672" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.005549" y="0.003306" z="0.035672" status="filled"/>
      <marker id="13" x="-0.006077" y="-0.001595" z="0.037953" status="seen"/>
      <marker id="14" x="-0.009103" y="0.000602" z="0.042711" status="seen"/>
      <marker id="15" x="-0.009430" y="-0.000115" z="0.039323" status="seen"/>
      <marker id="16" x="-0.014307" y="-0.000677" z="0.045974" status="seen"/>
      <marker id="17" x="-0.000363" y="-0.000483" z="0.000000" status="seen"/>
    </frame>
    <frame id="6">
      <marker id="1" x="0.037396" y="0.000975" z="0.110676" status="seen"/>
      <marker id="2" x="0.023979" y="0.003108" z="0.093530" status="filled"/>
      <marker id="3" x="0.027091" y="0.001092" z="0.359110" status="filled"/>
      <marker id="4" x="0.015077" y="0.008662" z="0.093530" status="filled"/>
      <marker id="5" x="0.011993" y="-0.003469" z="0.359112" status="filled"/>
      <marker id="6" x="0.007333" y="0.010850" z="0.089366" status="filled"/>
      <marker id="7" x="0.005661" y="-0.005285" z="-0.309272" status="seen"/>
      <marker id="8" x="0.000192" y="0.011700" z="0.089366" status="filled"/>
      <marker id="9" x="0.000072" y="-0.007518" z="0.110594" status="seen"/>
      <marker id="10" x="-0.005504" y="0.010039" z="0.102151" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.014881" y="0.008328" z="0.102151" status="filled"/>
      <marker id="13" x="-0.014108" y="-0.004091" z="0.100165" status="seen"/>
      <marker id="14" x="-0.024274" y="0.004078" z="0.109240" status="seen"/>
      <marker id="15" x="-0.023972" y="-0.000576" z="0.109014" status="seen"/>
      <marker id="16" x="-0.036125" y="0.000529" z="0.118663" status="seen"/>
      <marker id="17" x="-0.000096" y="-0.000402" z="0.000000" status="seen"/>
    </frame>
    <frame id="7">
      <marker id="1" x="0.054185" y="0.003572" z="0.159267" status="seen"/>
      <marker id="2" x="0.034285" y="0.007270" z="0.137117" status="filled"/>
      <marker id="3" x="0.038090" y="0.000253" z="0.521525" status="filled"/>
      <marker id="4" x="0.021129" y="0.012879" z="0.137119" status="filled"/>
      <marker id="5" x="0.017307" y="-0.004867" z="0.521525" status="filled"/>
      <marker id="6" x="0.009696" y="0.016010" z="0.129088" status="filled"/>
      <marker id="7" x="0.008061" y="-0.009112" z="-0.263752" status="seen"/>
      <marker id="8" x="-0.000123" y="0.016151" z="0.129088" status="filled"/>
      <marker id="9" x="0.002130" y="-0.010068" z="0.249067" status="filled"/>
      <marker id="10" x="-0.008996" y="0.015781" z="0.145818" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.020413" y="0.012550" z="0.145818" status="filled"/>
      <marker id="13" x="-0.020810" y="-0.006729" z="0.167161" status="filled"/>
      <marker id="14" x="-0.034198" y="0.008467" z="0.158173" status="seen"/>
      <marker id="15" x="-0.034431" y="-0.001128" z="0.159688" status="seen"/>
      <marker id="16" x="-0.051759" y="0.002272" z="0.171996" status="seen"/>
      <marker id="17" x="-0.000240" y="-0.000118" z="0.000792" status="seen"/>
    </frame>
    <frame id="8">
      <marker id="1" x="0.065152" y="0.003018" z="0.191173" status="seen"/>
      <marker id="2" x="0.040597" y="0.008812" z="0.168958" status="filled"/>
      <marker id="3" x="0.045116" y="-0.001583" z="0.549716" status="filled"/>
      <marker id="4" x="0.025159" y="0.016027" z="0.168959" status="filled"/>
      <marker id="5" x="0.021554" y="-0.005953" z="0.549717" status="filled"/>
      <marker id="6" x="0.012188" y="0.020543" z="0.157814" status="filled"/>
      <marker id="7" x="0.010045" y="-0.010010" z="-0.233007" status="seen"/>
      <marker id="8" x="-0.000089" y="0.020115" z="0.157814" status="filled"/>
      <marker id="9" x="0.001680" y="-0.012151" z="0.277259" status="filled"/>
      <marker id="10" x="-0.010224" y="0.019311" z="0.179284" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.024574" y="0.016687" z="0.179284" status="filled"/>
      <marker id="13" x="-0.025254" y="-0.007578" z="0.182714" status="filled"/>
      <marker id="14" x="-0.040474" y="0.010481" z="0.190407" status="seen"/>
      <marker id="15" x="-0.041515" y="-0.000200" z="0.194114" status="seen"/>
      <marker id="16" x="-0.061709" y="0.003688" z="0.209152" status="seen"/>
      <marker id="17" x="-0.000218" y="-0.000767" z="0.000792" status="seen"/>
    </frame>
    <frame id="9">
      <marker id="1" x="0.074132" y="0.003642" z="0.219833" status="seen"/>
      <marker id="2" x="0.048017" y="0.011375" z="0.194229" status="filled"/>
      <marker id="3" x="0.051903" y="-0.002608" z="0.577157" status="filled"/>
      <marker id="4" x="0.028956" y="0.017373" z="0.194229" status="filled"/>
      <marker id="5" x="0.025428" y="-0.007617" z="0.577157" status="filled"/>
      <marker id="6" x="0.012694" y="0.023955" z="0.184403" status="filled"/>
      <marker id="7" x="0.011609" y="-0.013106" z="-0.207360" status="seen"/>
      <marker id="8" x="0.000387" y="0.024688" z="0.184403" status="filled"/>
      <marker id="9" x="0.001328" y="-0.014529" z="0.304700" status="filled"/>
      <marker id="10" x="-0.012761" y="0.023046" z="0.209722" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.028682" y="0.018041" z="0.209722" status="filled"/>
      <marker id="13" x="-0.028772" y="-0.008140" z="0.210976" status="filled"/>
      <marker id="14" x="-0.047538" y="0.012410" z="0.222341" status="seen"/>
      <marker id="15" x="-0.047625" y="-0.001169" z="0.223993" status="seen"/>
      <marker id="16" x="-0.071421" y="0.003137" z="0.240420" status="seen"/>
      <marker id="17" x="-0.000218" y="-0.000767" z="0.000000" status="seen"/>
    </frame>
    <frame id="10">
      <marker id="1" x="0.084147" y="0.004676" z="0.246238" status="seen"/>
      <marker id="2" x="0.053590" y="0.013003" z="0.219541" status="filled"/>
      <marker id="3" x="0.058830" y="-0.002333" z="0.600640" status="filled"/>
      <marker id="4" x="0.032974" y="0.021570" z="0.219543" status="filled"/>
      <marker id="5" x="0.029183" y="-0.009600" z="0.600640" status="filled"/>
      <marker id="6" x="0.014383" y="0.027154" z="0.207855" status="filled"/>
      <marker id="7" x="0.013254" y="-0.014524" z="-0.181749" status="seen"/>
      <marker id="8" x="-0.000012" y="0.027533" z="0.207855" status="filled"/>
      <marker id="9" x="0.001773" y="-0.016358" z="0.328184" status="filled"/>
      <marker id="10" x="-0.013688" y="0.026000" z="0.235091" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.032496" y="0.019829" z="0.235091" status="filled"/>
      <marker id="13" x="-0.032258" y="-0.010371" z="0.257579" status="filled"/>
      <marker id="14" x="-0.053637" y="0.013776" z="0.253400" status="seen"/>
      <marker id="15" x="-0.054560" y="-0.001538" z="0.253600" status="seen"/>
      <marker id="16" x="-0.080759" y="0.004209" z="0.272030" status="seen"/>
      <marker id="17" x="-0.000035" y="-0.000839" z="0.000000" status="seen"/>
    </frame>
    <frame id="11">
      <marker id="1" x="0.093150" y="0.004987" z="0.273145" status="seen"/>
      <marker id="2" x="0.060362" y="0.014201" z="0.244464" status="filled"/>
      <marker id="3" x="0.064221" y="-0.003560" z="0.624380" status="filled"/>
      <marker id="4" x="0.036856" y="0.024356" z="0.244464" status="filled"/>
      <marker id="5" x="0.032477" y="-0.010631" z="0.624380" status="filled"/>
      <marker id="6" x="0.016564" y="0.029058" z="0.232859" status="filled"/>
      <marker id="7" x="0.014704" y="-0.017098" z="-0.157447" status="seen"/>
      <marker id="8" x="0.000381" y="0.030113" z="0.232859" status="filled"/>
      <marker id="9" x="0.001756" y="-0.018628" z="0.351922" status="filled"/>
      <marker id="10" x="-0.014973" y="0.028471" z="0.262134" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.036274" y="0.024882" z="0.262133" status="filled"/>
      <marker id="13" x="-0.036510" y="-0.012473" z="0.266351" status="filled"/>
      <marker id="14" x="-0.059958" y="0.014769" z="0.281215" status="seen"/>
      <marker id="15" x="-0.060327" y="-0.002329" z="0.281535" status="seen"/>
      <marker id="16" x="-0.090377" y="0.003158" z="0.302561" status="seen"/>
      <marker id="17" x="-0.000131" y="-0.001889" z="0.000000" status="seen"/>
    </frame>
    <frame id="12">
      <marker id="1" x="0.101919" y="0.004855" z="0.298553" status="seen"/>
      <marker id="2" x="0.066065" y="0.016275" z="0.266682" status="filled"/>
      <marker id="3" x="0.069415" y="-0.005529" z="0.644990" status="filled"/>
      <marker id="4" x="0.039732" y="0.025221" z="0.266683" status="filled"/>
      <marker id="5" x="0.035738" y="-0.015055" z="0.644991" status="filled"/>
      <marker id="6" x="0.017477" y="0.031737" z="0.253603" status="filled"/>
      <marker id="7" x="0.016121" y="-0.023178" z="-0.133994" status="seen"/>
      <marker id="8" x="0.000372" y="0.033100" z="0.253603" status="filled"/>
      <marker id="9" x="0.002155" y="-0.023166" z="0.372533" status="filled"/>
      <marker id="10" x="-0.017199" y="0.032373" z="0.286754" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.038938" y="0.025700" z="0.286754" status="filled"/>
      <marker id="13" x="-0.040213" y="-0.015218" z="0.307175" status="filled"/>
      <marker id="14" x="-0.065018" y="0.016550" z="0.306554" status="seen"/>
      <marker id="15" x="-0.066204" y="-0.005626" z="0.306636" status="seen"/>
      <marker id="16" x="-0.099413" y="0.002877" z="0.330796" status="seen"/>
      <marker id="17" x="-0.000240" y="-0.004721" z="-0.000853" status="seen"/>
    </frame>
    <frame id="13">
      <marker id="1" x="0.108986" y="0.001639" z="0.318014" status="seen"/>
      <marker id="2" x="0.070616" y="0.018246" z="0.287759" status="filled"/>
      <marker id="3" x="0.074629" y="-0.014378" z="0.661278" status="filled"/>
      <marker id="4" x="0.042874" y="0.029967" z="0.287761" status="filled"/>
      <marker id="5" x="0.038662" y="-0.023848" z="0.661279" status="filled"/>
      <marker id="6" x="0.018681" y="0.037069" z="0.275391" status="filled"/>
      <marker id="7" x="0.017576" y="-0.033401" z="-0.117587" status="seen"/>
      <marker id="8" x="0.000531" y="0.036907" z="0.275391" status="filled"/>
      <marker id="9" x="0.002289" y="-0.034196" z="0.388822" status="filled"/>
      <marker id="10" x="-0.018484" y="0.037003" z="0.309774" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.042611" y="0.028848" z="0.309774" status="filled"/>
      <marker id="13" x="-0.042475" y="-0.024886" z="0.325584" status="filled"/>
      <marker id="14" x="-0.069889" y="0.019304" z="0.331253" status="seen"/>
      <marker id="15" x="-0.071123" y="-0.014428" z="0.325900" status="seen"/>
      <marker id="16" x="-0.106969" y="-0.000963" z="0.353459" status="seen"/>
      <marker id="17" x="0.000017" y="-0.016874" z="-0.006454" status="seen"/>
    </frame>
    <frame id="14">
      <marker id="1" x="0.116902" y="-0.006061" z="0.334197" status="seen"/>
      <marker id="2" x="0.074455" y="0.021098" z="0.304845" status="filled"/>
      <marker id="3" x="0.079018" y="-0.030824" z="0.671463" status="filled"/>
      <marker id="4" x="0.045558" y="0.034638" z="0.304845" status="filled"/>
      <marker id="5" x="0.041571" y="-0.042996" z="0.671464" status="filled"/>
      <marker id="6" x="0.020192" y="0.042389" z="0.290016" status="filled"/>
      <marker id="7" x="0.019074" y="-0.050611" z="-0.106982" status="seen"/>
      <marker id="8" x="0.000425" y="0.042547" z="0.290016" status="filled"/>
      <marker id="9" x="0.002135" y="-0.053492" z="0.399007" status="filled"/>
      <marker id="10" x="-0.019207" y="0.041060" z="0.327964" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.044036" y="0.033394" z="0.327962" status="filled"/>
      <marker id="13" x="-0.044967" y="-0.044452" z="0.339153" status="filled"/>
      <marker id="14" x="-0.074414" y="0.022053" z="0.350030" status="seen"/>
      <marker id="15" x="-0.075430" y="-0.031694" z="0.340633" status="seen"/>
      <marker id="16" x="-0.113577" y="-0.007761" z="0.369743" status="seen"/>
      <marker id="17" x="0.000016" y="-0.042129" z="-0.017457" status="seen"/>
    </frame>
    <frame id="15">
      <marker id="1" x="0.122099" y="-0.018963" z="0.340781" status="seen"/>
      <marker id="2" x="0.077499" y="0.025492" z="0.315484" status="filled"/>
      <marker id="3" x="0.082871" y="-0.058327" z="0.674531" status="filled"/>
      <marker id="4" x="0.047406" y="0.038690" z="0.315485" status="filled"/>
      <marker id="5" x="0.043130" y="-0.071087" z="0.674533" status="filled"/>
      <marker id="6" x="0.021042" y="0.047394" z="0.301583" status="filled"/>
      <marker id="7" x="0.019490" y="-0.081835" z="-0.103308" status="seen"/>
      <marker id="8" x="0.000438" y="0.048953" z="0.301583" status="filled"/>
      <marker id="9" x="0.002219" y="-0.084264" z="0.402075" status="filled"/>
      <marker id="10" x="-0.019871" y="0.047595" z="0.340165" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.047299" y="0.040371" z="0.340165" status="filled"/>
      <marker id="13" x="-0.047062" y="-0.073339" z="0.339502" status="filled"/>
      <marker id="14" x="-0.077570" y="0.025818" z="0.364144" status="seen"/>
      <marker id="15" x="-0.078990" y="-0.058745" z="0.342891" status="seen"/>
      <marker id="16" x="-0.119155" y="-0.020196" z="0.377802" status="seen"/>
      <marker id="17" x="-0.000061" y="-0.080455" z="-0.036661" status="seen"/>
    </frame>
    <frame id="16">
      <marker id="1" x="0.128487" y="-0.037832" z="0.349630" status="seen"/>
      <marker id="2" x="0.080870" y="0.027822" z="0.327636" status="filled"/>
      <marker id="3" x="0.086165" y="-0.096459" z="0.674913" status="filled"/>
      <marker id="4" x="0.048976" y="0.043220" z="0.327637" status="filled"/>
      <marker id="5" x="0.044772" y="-0.112920" z="0.674915" status="filled"/>
      <marker id="6" x="0.021845" y="0.053159" z="0.313007" status="filled"/>
      <marker id="7" x="0.020856" y="-0.125434" z="-0.104677" status="seen"/>
      <marker id="8" x="0.000190" y="0.053373" z="0.313007" status="filled"/>
      <marker id="9" x="0.002200" y="-0.127198" z="0.402457" status="filled"/>
      <marker id="10" x="-0.021021" y="0.052533" z="0.354977" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.048425" y="0.043563" z="0.354977" status="filled"/>
      <marker id="13" x="-0.049338" y="-0.114861" z="0.341990" status="filled"/>
      <marker id="14" x="-0.081030" y="0.027192" z="0.380702" status="seen"/>
      <marker id="15" x="-0.081788" y="-0.096909" z="0.343172" status="seen"/>
      <marker id="16" x="-0.126027" y="-0.039393" z="0.389970" status="seen"/>
      <marker id="17" x="0.000218" y="-0.137725" z="-0.060346" status="seen"/>
    </frame>
  </unit>
  <unit from="0" to="19" method="dtw-medoid" frames="17" instances="2" used="2" representative="v01_back_1">
    <instance participant="P01" take="v01_back" k="1" source_start="0" source_end="16" file="results/P01/vtu/0-19/v01_back_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.000935"/>
    <instance participant="P01" take="w_map_1" k="1" source_start="0" source_end="16" file="results/P01/vtu/0-19/w_map_1_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.000935"/>
    <frame id="0">
      <marker id="1" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="2" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="3" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="4" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="5" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="6" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="9" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="10" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000000" y="0.000000" z="0.000000" status="filled"/>
      <marker id="13" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="14" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="15" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="16" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
      <marker id="17" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
    </frame>
    <frame id="1">
      <marker id="1" x="-0.000378" y="0.000056" z="-0.000878" status="seen"/>
      <marker id="2" x="0.000315" y="0.000883" z="0.000706" status="seen"/>
      <marker id="3" x="0.000296" y="-0.000235" z="0.001141" status="seen"/>
      <marker id="4" x="-0.000075" y="-0.000851" z="0.000516" status="filled"/>
      <marker id="5" x="-0.000010" y="0.000586" z="0.037669" status="filled"/>
      <marker id="6" x="-0.000446" y="-0.000105" z="0.000515" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000122" y="-0.000364" z="0.000515" status="filled"/>
      <marker id="9" x="0.000285" y="-0.000527" z="0.065684" status="filled"/>
      <marker id="10" x="0.000031" y="0.000455" z="-0.001044" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000150" y="-0.000207" z="-0.001044" status="filled"/>
      <marker id="13" x="-0.000189" y="-0.001035" z="-0.000060" status="seen"/>
      <marker id="14" x="-0.000271" y="-0.001509" z="-0.001055" status="seen"/>
      <marker id="15" x="-0.000372" y="0.000020" z="-0.000005" status="seen"/>
      <marker id="16" x="-0.000174" y="-0.000212" z="0.000058" status="seen"/>
      <marker id="17" x="-0.000267" y="-0.000081" z="0.000863" status="seen"/>
    </frame>
    <frame id="2">
      <marker id="1" x="-0.000169" y="-0.000168" z="-0.000497" status="seen"/>
      <marker id="2" x="0.000363" y="0.001973" z="-0.000506" status="seen"/>
      <marker id="3" x="0.000147" y="0.000593" z="0.001295" status="seen"/>
      <marker id="4" x="-0.000064" y="-0.000851" z="0.000722" status="filled"/>
      <marker id="5" x="0.000191" y="-0.001105" z="0.036521" status="filled"/>
      <marker id="6" x="-0.000513" y="-0.000491" z="0.000722" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000274" y="-0.000158" z="0.000722" status="filled"/>
      <marker id="9" x="0.000110" y="-0.000172" z="0.064536" status="filled"/>
      <marker id="10" x="0.000230" y="-0.000182" z="0.000011" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000112" y="-0.000689" z="0.000009" status="filled"/>
      <marker id="13" x="-0.000491" y="0.000220" z="0.000000" status="seen"/>
      <marker id="14" x="-0.000182" y="-0.000620" z="-0.000952" status="seen"/>
      <marker id="15" x="-0.000448" y="-0.000489" z="-0.000489" status="seen"/>
      <marker id="16" x="-0.000010" y="0.000067" z="-0.000242" status="seen"/>
      <marker id="17" x="-0.000026" y="0.000038" z="0.000000" status="seen"/>
    </frame>
    <frame id="3">
      <marker id="1" x="-0.000349" y="-0.000140" z="-0.000494" status="seen"/>
      <marker id="2" x="0.000578" y="0.000390" z="0.001135" status="seen"/>
      <marker id="3" x="0.000160" y="0.000713" z="0.001531" status="seen"/>
      <marker id="4" x="0.000227" y="-0.000204" z="0.001112" status="filled"/>
      <marker id="5" x="0.000039" y="-0.000840" z="0.036263" status="filled"/>
      <marker id="6" x="-0.000283" y="0.000019" z="0.001112" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000069" y="-0.000794" z="0.001112" status="filled"/>
      <marker id="9" x="-0.000175" y="0.000291" z="0.064278" status="filled"/>
      <marker id="10" x="-0.000085" y="0.000797" z="-0.000709" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000269" y="0.000142" z="-0.000709" status="filled"/>
      <marker id="13" x="-0.000532" y="-0.000132" z="0.000746" status="seen"/>
      <marker id="14" x="-0.000375" y="-0.001657" z="0.000019" status="seen"/>
      <marker id="15" x="-0.000290" y="-0.000319" z="-0.000408" status="seen"/>
      <marker id="16" x="-0.000080" y="-0.000481" z="-0.000230" status="seen"/>
      <marker id="17" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
    </frame>
    <frame id="4">
      <marker id="1" x="-0.000145" y="-0.001052" z="0.000107" status="seen"/>
      <marker id="2" x="-0.000067" y="-0.000061" z="0.000734" status="seen"/>
      <marker id="3" x="-0.000165" y="0.000101" z="-0.000297" status="seen"/>
      <marker id="4" x="-0.000053" y="0.000355" z="0.000362" status="filled"/>
      <marker id="5" x="0.000039" y="-0.000840" z="0.001773" status="seen"/>
      <marker id="6" x="-0.000190" y="-0.000401" z="0.000362" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000298" y="-0.000381" z="0.000362" status="filled"/>
      <marker id="9" x="0.000077" y="-0.000156" z="0.064149" status="filled"/>
      <marker id="10" x="0.000031" y="-0.000446" z="-0.001225" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000118" y="-0.000113" z="-0.001227" status="filled"/>
      <marker id="13" x="-0.000471" y="-0.000543" z="-0.000155" status="seen"/>
      <marker id="14" x="0.000242" y="-0.000013" z="0.000452" status="seen"/>
      <marker id="15" x="-0.000152" y="-0.000172" z="-0.000445" status="seen"/>
      <marker id="16" x="-0.000123" y="-0.000481" z="0.000327" status="seen"/>
      <marker id="17" x="0.000096" y="0.000402" z="0.000000" status="seen"/>
    </frame>
    <frame id="5">
      <marker id="1" x="-0.000002" y="-0.001052" z="-0.000349" status="seen"/>
      <marker id="2" x="0.000125" y="0.001298" z="0.001227" status="seen"/>
      <marker id="3" x="0.000485" y="0.000653" z="0.000356" status="seen"/>
      <marker id="4" x="0.000033" y="-0.000483" z="0.001036" status="filled"/>
      <marker id="5" x="-0.000064" y="-0.000124" z="0.036759" status="filled"/>
      <marker id="6" x="-0.000162" y="0.000086" z="0.001036" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000115" y="-0.000520" z="0.001034" status="filled"/>
      <marker id="9" x="0.000119" y="-0.000501" z="0.064774" status="filled"/>
      <marker id="10" x="0.000070" y="0.000980" z="-0.000324" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.000005" y="0.000000" z="-0.000326" status="filled"/>
      <marker id="13" x="-0.000367" y="-0.000187" z="0.000746" status="seen"/>
      <marker id="14" x="0.000071" y="-0.001188" z="-0.001017" status="seen"/>
      <marker id="15" x="-0.000134" y="0.000158" z="0.000502" status="seen"/>
      <marker id="16" x="0.000024" y="0.000973" z="0.000265" status="seen"/>
      <marker id="17" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
    </frame>
    <frame id="6">
      <marker id="1" x="-0.000366" y="0.001162" z="-0.000883" status="seen"/>
      <marker id="2" x="-0.000091" y="0.001509" z="-0.000442" status="seen"/>
      <marker id="3" x="0.000010" y="0.000877" z="0.001622" status="seen"/>
      <marker id="4" x="0.000240" y="-0.000204" z="0.001595" status="filled"/>
      <marker id="5" x="-0.000023" y="-0.000895" z="0.037258" status="filled"/>
      <marker id="6" x="-0.000841" y="0.000535" z="0.001595" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000297" y="-0.000381" z="0.001593" status="filled"/>
      <marker id="9" x="0.000229" y="0.000000" z="0.065273" status="filled"/>
      <marker id="10" x="0.000009" y="-0.000457" z="-0.000753" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000131" y="-0.000689" z="-0.000753" status="filled"/>
      <marker id="13" x="-0.000210" y="-0.001228" z="-0.000030" status="seen"/>
      <marker id="14" x="0.000203" y="-0.000663" z="-0.000268" status="seen"/>
      <marker id="15" x="-0.000141" y="0.000373" z="-0.001280" status="seen"/>
      <marker id="16" x="0.000010" y="0.000973" z="-0.000717" status="seen"/>
      <marker id="17" x="0.000096" y="0.000402" z="0.000000" status="seen"/>
    </frame>
    <frame id="7">
      <marker id="1" x="-0.001123" y="0.000212" z="-0.000957" status="seen"/>
      <marker id="2" x="-0.000623" y="0.000467" z="0.001064" status="seen"/>
      <marker id="3" x="0.000284" y="0.000969" z="0.001853" status="seen"/>
      <marker id="4" x="-0.000034" y="0.000764" z="0.000109" status="filled"/>
      <marker id="5" x="-0.000062" y="-0.001338" z="0.037900" status="filled"/>
      <marker id="6" x="-0.000186" y="-0.000455" z="0.000107" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000245" y="-0.001123" z="0.000107" status="filled"/>
      <marker id="9" x="-0.000159" y="-0.000803" z="0.065915" status="filled"/>
      <marker id="10" x="0.000191" y="0.000584" z="-0.000839" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000123" y="-0.000129" z="-0.000839" status="filled"/>
      <marker id="13" x="-0.000230" y="-0.001556" z="0.000532" status="seen"/>
      <marker id="14" x="0.000606" y="-0.000328" z="-0.000223" status="seen"/>
      <marker id="15" x="0.000165" y="0.000010" z="-0.000718" status="seen"/>
      <marker id="16" x="0.000020" y="0.001332" z="-0.001111" status="seen"/>
      <marker id="17" x="0.000183" y="-0.000070" z="0.000000" status="seen"/>
    </frame>
    <frame id="8">
      <marker id="1" x="-0.001422" y="0.001051" z="-0.000960" status="seen"/>
      <marker id="2" x="-0.000350" y="0.001171" z="0.000063" status="seen"/>
      <marker id="3" x="-0.000388" y="0.000047" z="0.000697" status="seen"/>
      <marker id="4" x="-0.000242" y="0.000040" z="0.000054" status="filled"/>
      <marker id="5" x="-0.000090" y="0.000154" z="0.036995" status="filled"/>
      <marker id="6" x="-0.000825" y="-0.000755" z="0.000054" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000008" y="-0.000363" z="0.000054" status="filled"/>
      <marker id="9" x="-0.000267" y="0.000412" z="0.065010" status="filled"/>
      <marker id="10" x="0.000077" y="0.000981" z="-0.000173" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000192" y="-0.001645" z="-0.000175" status="filled"/>
      <marker id="13" x="-0.000119" y="-0.000040" z="0.000153" status="seen"/>
      <marker id="14" x="0.000557" y="-0.000621" z="-0.001734" status="seen"/>
      <marker id="15" x="0.000237" y="0.000506" z="-0.000446" status="seen"/>
      <marker id="16" x="0.000365" y="0.001266" z="-0.000623" status="seen"/>
      <marker id="17" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
    </frame>
    <frame id="9">
      <marker id="1" x="-0.001227" y="-0.000076" z="-0.001647" status="seen"/>
      <marker id="2" x="-0.000464" y="0.001110" z="0.000077" status="seen"/>
      <marker id="3" x="-0.000406" y="0.000712" z="-0.002055" status="seen"/>
      <marker id="4" x="-0.000474" y="-0.001160" z="0.000679" status="filled"/>
      <marker id="5" x="-0.000171" y="-0.001016" z="0.000674" status="seen"/>
      <marker id="6" x="-0.000782" y="-0.000436" z="0.000679" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000189" y="-0.000125" z="0.000679" status="filled"/>
      <marker id="9" x="0.000276" y="-0.000598" z="0.063308" status="filled"/>
      <marker id="10" x="0.000035" y="0.000450" z="-0.000589" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000342" y="-0.000540" z="-0.000589" status="filled"/>
      <marker id="13" x="-0.000014" y="-0.001466" z="0.000000" status="seen"/>
      <marker id="14" x="0.000280" y="-0.000133" z="0.000362" status="seen"/>
      <marker id="15" x="0.000426" y="0.000409" z="-0.001535" status="seen"/>
      <marker id="16" x="0.000573" y="0.000373" z="-0.001401" status="seen"/>
      <marker id="17" x="0.000096" y="0.000402" z="0.000000" status="seen"/>
    </frame>
    <frame id="10">
      <marker id="1" x="-0.002063" y="0.000276" z="-0.004093" status="seen"/>
      <marker id="2" x="-0.001189" y="-0.000156" z="-0.000606" status="seen"/>
      <marker id="3" x="-0.000550" y="0.000487" z="-0.001025" status="seen"/>
      <marker id="4" x="-0.000444" y="-0.000539" z="-0.000007" status="filled"/>
      <marker id="5" x="-0.000505" y="-0.000644" z="0.037855" status="filled"/>
      <marker id="6" x="-0.000930" y="-0.001100" z="-0.000007" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000386" y="0.000897" z="-0.000008" status="filled"/>
      <marker id="9" x="-0.000042" y="0.000187" z="0.065869" status="filled"/>
      <marker id="10" x="0.000345" y="0.000455" z="-0.001345" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000517" y="-0.000672" z="-0.001347" status="filled"/>
      <marker id="13" x="0.000253" y="-0.000936" z="-0.000030" status="seen"/>
      <marker id="14" x="0.001376" y="-0.001992" z="-0.003431" status="seen"/>
      <marker id="15" x="0.000605" y="0.000335" z="-0.000515" status="seen"/>
      <marker id="16" x="0.000847" y="-0.000183" z="-0.002317" status="seen"/>
      <marker id="17" x="0.000061" y="-0.000436" z="0.000000" status="seen"/>
    </frame>
    <frame id="11">
      <marker id="1" x="-0.002802" y="-0.000296" z="-0.004715" status="seen"/>
      <marker id="2" x="-0.001662" y="0.000516" z="-0.001424" status="seen"/>
      <marker id="3" x="-0.001106" y="-0.001284" z="-0.002756" status="seen"/>
      <marker id="4" x="-0.000771" y="-0.000307" z="0.001228" status="filled"/>
      <marker id="5" x="-0.001123" y="-0.001577" z="0.000098" status="seen"/>
      <marker id="6" x="-0.000734" y="0.000861" z="0.001228" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000052" y="-0.001062" z="0.001226" status="filled"/>
      <marker id="9" x="0.000262" y="-0.001663" z="0.062914" status="filled"/>
      <marker id="10" x="0.000236" y="0.000016" z="-0.000395" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000882" y="0.000928" z="-0.000397" status="filled"/>
      <marker id="13" x="0.000819" y="-0.001719" z="-0.000550" status="seen"/>
      <marker id="14" x="0.001538" y="-0.000761" z="-0.003990" status="seen"/>
      <marker id="15" x="0.001265" y="-0.000242" z="-0.002015" status="seen"/>
      <marker id="16" x="0.001749" y="-0.001906" z="-0.003504" status="seen"/>
      <marker id="17" x="0.000018" y="-0.001030" z="0.000000" status="seen"/>
    </frame>
    <frame id="12">
      <marker id="1" x="-0.003217" y="-0.001326" z="-0.006272" status="seen"/>
      <marker id="2" x="-0.002594" y="-0.001046" z="-0.002858" status="seen"/>
      <marker id="3" x="-0.001642" y="-0.003503" z="-0.003583" status="seen"/>
      <marker id="4" x="-0.001725" y="-0.000680" z="0.000139" status="filled"/>
      <marker id="5" x="-0.001538" y="-0.004211" z="-0.000312" status="seen"/>
      <marker id="6" x="-0.001014" y="-0.000419" z="0.000138" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000069" y="0.000083" z="0.000138" status="filled"/>
      <marker id="9" x="-0.000193" y="-0.003720" z="0.061656" status="filled"/>
      <marker id="10" x="0.000465" y="0.000153" z="0.000742" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.001812" y="0.000884" z="0.000740" status="filled"/>
      <marker id="13" x="0.001326" y="-0.006096" z="-0.002798" status="seen"/>
      <marker id="14" x="0.002493" y="-0.001614" z="-0.005777" status="seen"/>
      <marker id="15" x="0.001446" y="-0.002594" z="-0.003668" status="seen"/>
      <marker id="16" x="0.002565" y="-0.001580" z="-0.006222" status="seen"/>
      <marker id="17" x="0.000114" y="-0.003844" z="-0.001333" status="seen"/>
    </frame>
    <frame id="13">
      <marker id="1" x="-0.004671" y="-0.004930" z="-0.010056" status="seen"/>
      <marker id="2" x="-0.003646" y="-0.000761" z="-0.004281" status="seen"/>
      <marker id="3" x="-0.002882" y="-0.010473" z="-0.010469" status="seen"/>
      <marker id="4" x="-0.002666" y="-0.001525" z="0.000759" status="filled"/>
      <marker id="5" x="-0.002676" y="-0.010571" z="-0.003386" status="seen"/>
      <marker id="6" x="-0.001437" y="-0.001164" z="0.000757" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000310" y="0.000171" z="0.000757" status="filled"/>
      <marker id="9" x="-0.000091" y="-0.012578" z="0.060486" status="filled"/>
      <marker id="10" x="0.000879" y="0.000297" z="-0.000511" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.002941" y="-0.000473" z="-0.000513" status="filled"/>
      <marker id="13" x="0.001769" y="-0.012352" z="-0.006831" status="seen"/>
      <marker id="14" x="0.002795" y="-0.001581" z="-0.007507" status="seen"/>
      <marker id="15" x="0.002781" y="-0.011078" z="-0.009367" status="seen"/>
      <marker id="16" x="0.004611" y="-0.005668" z="-0.011863" status="seen"/>
      <marker id="17" x="-0.000027" y="-0.016144" z="-0.008007" status="seen"/>
    </frame>
    <frame id="14">
      <marker id="1" x="-0.006333" y="-0.011177" z="-0.017331" status="seen"/>
      <marker id="2" x="-0.004968" y="-0.002325" z="-0.005982" status="seen"/>
      <marker id="3" x="-0.004400" y="-0.024116" z="-0.017814" status="seen"/>
      <marker id="4" x="-0.003232" y="-0.003469" z="-0.000549" status="filled"/>
      <marker id="5" x="-0.003200" y="-0.024638" z="-0.011529" status="seen"/>
      <marker id="6" x="-0.001969" y="-0.003292" z="-0.000549" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000137" y="-0.001538" z="-0.000550" status="filled"/>
      <marker id="9" x="0.000229" y="-0.025823" z="0.054251" status="filled"/>
      <marker id="10" x="0.001712" y="-0.002721" z="-0.001319" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.003943" y="-0.002019" z="-0.001320" status="filled"/>
      <marker id="13" x="0.002711" y="-0.022899" z="-0.014140" status="seen"/>
      <marker id="14" x="0.004827" y="-0.002875" z="-0.010523" status="seen"/>
      <marker id="15" x="0.005048" y="-0.022555" z="-0.017748" status="seen"/>
      <marker id="16" x="0.005302" y="-0.010916" z="-0.017389" status="seen"/>
      <marker id="17" x="0.000094" y="-0.037475" z="-0.017001" status="seen"/>
    </frame>
    <frame id="15">
      <marker id="1" x="-0.007363" y="-0.010949" z="-0.024672" status="seen"/>
      <marker id="2" x="-0.007534" y="-0.024451" z="0.059952" status="seen"/>
      <marker id="3" x="-0.006838" y="0.004094" z="0.043056" status="seen"/>
      <marker id="4" x="-0.005143" y="-0.024997" z="0.066303" status="filled"/>
      <marker id="5" x="-0.004995" y="0.002083" z="0.048647" status="seen"/>
      <marker id="6" x="-0.002292" y="-0.025236" z="0.066303" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000262" y="-0.025296" z="0.066303" status="filled"/>
      <marker id="9" x="0.000290" y="0.002599" z="0.112100" status="filled"/>
      <marker id="10" x="0.003214" y="-0.024504" z="0.068485" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.005672" y="-0.025787" z="0.068485" status="filled"/>
      <marker id="13" x="0.004996" y="0.002207" z="0.049571" status="seen"/>
      <marker id="14" x="0.007365" y="-0.024814" z="0.061647" status="seen"/>
      <marker id="15" x="0.006685" y="0.006337" z="0.044545" status="seen"/>
      <marker id="16" x="0.007083" y="-0.010122" z="-0.025142" status="seen"/>
      <marker id="17" x="-0.000021" y="-0.064706" z="-0.031151" status="seen"/>
    </frame>
    <frame id="16">
      <marker id="1" x="-0.010646" y="-0.016922" z="-0.034186" status="seen"/>
      <marker id="2" x="-0.010475" y="-0.032486" z="0.066525" status="seen"/>
      <marker id="3" x="-0.009837" y="-0.001443" z="0.039834" status="seen"/>
      <marker id="4" x="-0.007775" y="-0.034249" z="0.071925" status="filled"/>
      <marker id="5" x="-0.006921" y="-0.001957" z="0.047933" status="seen"/>
      <marker id="6" x="-0.003885" y="-0.033350" z="0.071925" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000060" y="-0.034014" z="0.071925" status="filled"/>
      <marker id="9" x="0.000008" y="-0.003973" z="0.113117" status="filled"/>
      <marker id="10" x="0.004000" y="-0.033706" z="0.078546" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.007562" y="-0.032629" z="0.078546" status="filled"/>
      <marker id="13" x="0.006330" y="-0.004278" z="0.047777" status="seen"/>
      <marker id="14" x="0.010840" y="-0.034008" z="0.065540" status="seen"/>
      <marker id="15" x="0.010112" y="-0.001627" z="0.041306" status="seen"/>
      <marker id="16" x="0.008980" y="-0.017529" z="-0.035562" status="seen"/>
      <marker id="17" x="0.000052" y="-0.095176" z="-0.048610" status="seen"/>
    </frame>
  </unit>
  <unit from="1" to="19" method="dtw-medoid" frames="4" instances="8" used="8" representative="w_antidisestablishmentarianism_1_1">
    <instance participant="P01" take="v01_cab" k="1" source_start="21" source_end="25" file="results/P01/vtu/1-19/v01_cab_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.238037"/>
    <instance participant="P01" take="v12_um_loll_boo" k="1" source_start="17" source_end="20" file="results/P01/vtu/1-19/v12_um_loll_boo_1.xml" seen_fraction="0.941176" used="true" dtw_cost="0.141246"/>
    <instance participant="P01" take="v14_um_shush_boo" k="1" source_start="17" source_end="20" file="results/P01/vtu/1-19/v14_um_shush_boo_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.237837"/>
    <instance participant="P01" take="w_antidisestablishmentarianism_1" k="1" source_start="41" source_end="44" file="results/P01/vtu/1-19/w_antidisestablishmentarianism_1_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.130112"/>
    <instance participant="P01" take="w_antidisestablishmentarianism_1" k="2" source_start="76" source_end="79" file="results/P01/vtu/1-19/w_antidisestablishmentarianism_1_2.xml" seen_fraction="0.882353" used="true" dtw_cost="0.148500"/>
    <instance participant="P01" take="w_antidisestablishmentarianism_2" k="1" source_start="43" source_end="46" file="results/P01/vtu/1-19/w_antidisestablishmentarianism_2_1.xml" seen_fraction="0.941176" used="true" dtw_cost="0.137885"/>
    <instance participant="P01" take="w_antidisestablishmentarianism_2" k="2" source_start="80" source_end="83" file="results/P01/vtu/1-19/w_antidisestablishmentarianism_2_2.xml" seen_fraction="0.941176" used="true" dtw_cost="0.158995"/>
    <instance participant="P01" take="w_map_1" k="1" source_start="20" source_end="23" file="results/P01/vtu/1-19/w_map_1_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.170682"/>
    <frame id="0">
      <marker id="1" x="-0.020965" y="-0.100279" z="-0.095358" status="seen"/>
      <marker id="2" x="-0.022571" y="0.045814" z="-0.024227" status="seen"/>
      <marker id="3" x="-0.020664" y="-0.238112" z="-0.121414" status="seen"/>
      <marker id="4" x="-0.015672" y="0.061295" z="0.002562" status="filled"/>
      <marker id="5" x="-0.014110" y="-0.254071" z="-0.095916" status="seen"/>
      <marker id="6" x="-0.006885" y="0.072368" z="0.002562" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000242" y="0.077021" z="0.002564" status="filled"/>
      <marker id="9" x="-0.000358" y="-0.266606" z="-0.016618" status="filled"/>
      <marker id="10" x="0.008655" y="0.072302" z="0.005787" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.015359" y="0.062781" z="0.005786" status="filled"/>
      <marker id="13" x="0.014694" y="-0.253002" z="-0.103907" status="seen"/>
      <marker id="14" x="0.022063" y="0.047484" z="-0.023891" status="seen"/>
      <marker id="15" x="0.020349" y="-0.240297" z="-0.125008" status="seen"/>
      <marker id="16" x="0.020563" y="-0.100540" z="-0.101071" status="seen"/>
      <marker id="17" x="0.000567" y="-0.356645" z="-0.173958" status="seen"/>
    </frame>
    <frame id="1">
      <marker id="1" x="-0.020065" y="-0.111314" z="-0.100774" status="seen"/>
      <marker id="2" x="-0.022701" y="0.045013" z="-0.019172" status="seen"/>
      <marker id="3" x="-0.020653" y="-0.260372" z="-0.127294" status="seen"/>
      <marker id="4" x="-0.015606" y="0.062928" z="0.008497" status="filled"/>
      <marker id="5" x="-0.014102" y="-0.277387" z="-0.102459" status="seen"/>
      <marker id="6" x="-0.007024" y="0.075077" z="0.008497" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000159" y="0.079135" z="0.008498" status="filled"/>
      <marker id="9" x="0.000165" y="-0.291715" z="-0.021185" status="filled"/>
      <marker id="10" x="0.008396" y="0.073357" z="0.008797" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.015392" y="0.064915" z="0.008795" status="filled"/>
      <marker id="13" x="0.014594" y="-0.274209" z="-0.108115" status="seen"/>
      <marker id="14" x="0.022250" y="0.047396" z="-0.019866" status="seen"/>
      <marker id="15" x="0.021131" y="-0.259525" z="-0.133731" status="seen"/>
      <marker id="16" x="0.019557" y="-0.111544" z="-0.104409" status="seen"/>
      <marker id="17" x="0.000094" y="-0.392114" z="-0.191666" status="seen"/>
    </frame>
    <frame id="2">
      <marker id="1" x="-0.016609" y="-0.084560" z="-0.085800" status="seen"/>
      <marker id="2" x="-0.020742" y="-0.025561" z="-0.005545" status="seen"/>
      <marker id="3" x="-0.017858" y="-0.134353" z="-0.111608" status="seen"/>
      <marker id="4" x="-0.013803" y="-0.013506" z="0.021517" status="filled"/>
      <marker id="5" x="-0.012657" y="-0.140580" z="-0.086075" status="seen"/>
      <marker id="6" x="-0.006171" y="-0.006956" z="0.021519" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000570" y="-0.004997" z="0.021519" status="filled"/>
      <marker id="9" x="-0.000011" y="-0.147585" z="-0.006815" status="filled"/>
      <marker id="10" x="0.007431" y="-0.007506" z="0.023723" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.013391" y="-0.014080" z="0.023721" status="filled"/>
      <marker id="13" x="0.012541" y="-0.139565" z="-0.093360" status="seen"/>
      <marker id="14" x="0.019657" y="-0.024610" z="-0.006360" status="seen"/>
      <marker id="15" x="0.018774" y="-0.133275" z="-0.117742" status="seen"/>
      <marker id="16" x="0.016365" y="-0.084431" z="-0.089303" status="seen"/>
      <marker id="17" x="0.000566" y="-0.380957" z="-0.186090" status="seen"/>
    </frame>
    <frame id="3">
      <marker id="1" x="-0.008201" y="-0.059302" z="-0.050320" status="seen"/>
      <marker id="2" x="-0.014366" y="-0.070480" z="0.097977" status="seen"/>
      <marker id="3" x="-0.012261" y="-0.038811" z="0.006528" status="seen"/>
      <marker id="4" x="-0.009717" y="-0.068319" z="0.120582" status="filled"/>
      <marker id="5" x="-0.008917" y="-0.036898" z="0.030433" status="seen"/>
      <marker id="6" x="-0.004796" y="-0.063481" z="0.120582" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000324" y="-0.064060" z="0.120582" status="filled"/>
      <marker id="9" x="0.000124" y="-0.037163" z="0.103984" status="filled"/>
      <marker id="10" x="0.005463" y="-0.064026" z="0.125624" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.010456" y="-0.066000" z="0.125622" status="filled"/>
      <marker id="13" x="0.009021" y="-0.037492" z="0.026887" status="seen"/>
      <marker id="14" x="0.014415" y="-0.069698" z="0.100050" status="seen"/>
      <marker id="15" x="0.012568" y="-0.039695" z="0.007751" status="seen"/>
      <marker id="16" x="0.007932" y="-0.060411" z="-0.053369" status="seen"/>
      <marker id="17" x="0.000245" y="-0.329333" z="-0.160914" status="seen"/>
    </frame>
  </unit>
  <unit from="2" to="14" method="dtw-medoid" frames="6" instances="2" used="2" representative="v02_sosh_1">
    <instance participant="P01" take="v02_sosh" k="1" source_start="21" source_end="25" file="results/P01/vtu/2-14/v02_sosh_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.027706"/>
    <instance participant="P01" take="w_wash_1" k="1" source_start="19" source_end="24" file="results/P01/vtu/2-14/w_wash_1_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.027706"/>
    <frame id="0">
      <marker id="1" x="0.030609" y="-0.209894" z="-0.014793" status="seen"/>
      <marker id="2" x="0.009475" y="0.031378" z="0.072336" status="seen"/>
      <marker id="3" x="0.012747" y="-0.423616" z="-0.085179" status="filled"/>
      <marker id="4" status="missing"/>
      <marker id="5" x="0.007384" y="-0.447652" z="-0.085177" status="filled"/>
      <marker id="6" x="0.003066" y="0.060893" z="0.085215" status="filled"/>
      <marker id="7" x="0.002918" y="-0.468036" z="-0.194483" status="seen"/>
      <marker id="8" x="-0.000111" y="0.064122" z="0.085216" status="filled"/>
      <marker id="9" x="0.000333" y="-0.474376" z="-0.037869" status="seen"/>
      <marker id="10" x="-0.001952" y="0.059934" z="0.096269" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.005817" y="0.049389" z="0.096269" status="filled"/>
      <marker id="13" x="-0.008008" y="-0.448653" z="-0.084216" status="seen"/>
      <marker id="14" x="-0.011730" y="0.031626" z="0.083791" status="seen"/>
      <marker id="15" x="-0.013004" y="-0.420257" z="-0.097853" status="seen"/>
      <marker id="16" x="-0.032656" y="-0.210923" z="-0.011587" status="seen"/>
      <marker id="17" x="0.000548" y="-0.621747" z="-0.294861" status="seen"/>
    </frame>
    <frame id="1">
      <marker id="1" x="0.036571" y="-0.229885" z="-0.005637" status="seen"/>
      <marker id="2" x="0.012753" y="0.031813" z="0.086716" status="seen"/>
      <marker id="3" x="0.016471" y="-0.459533" z="-0.083933" status="filled"/>
      <marker id="4" status="missing"/>
      <marker id="5" x="0.009250" y="-0.488459" z="-0.083933" status="filled"/>
      <marker id="6" x="0.004104" y="0.063109" z="0.101692" status="filled"/>
      <marker id="7" x="0.004284" y="-0.511108" z="-0.192961" status="seen"/>
      <marker id="8" x="-0.000042" y="0.065826" z="0.101694" status="filled"/>
      <marker id="9" x="0.000178" y="-0.517144" z="-0.035829" status="seen"/>
      <marker id="10" x="-0.003587" y="0.060749" z="0.113495" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.007851" y="0.050265" z="0.113495" status="filled"/>
      <marker id="13" x="-0.010626" y="-0.490321" z="-0.083417" status="seen"/>
      <marker id="14" x="-0.013991" y="0.031352" z="0.099220" status="seen"/>
      <marker id="15" x="-0.016526" y="-0.458792" z="-0.096368" status="seen"/>
      <marker id="16" x="-0.038221" y="-0.230173" z="-0.001405" status="seen"/>
      <marker id="17" x="0.000443" y="-0.676556" z="-0.321887" status="seen"/>
    </frame>
    <frame id="2">
      <marker id="1" x="0.044060" y="-0.231557" z="0.019702" status="seen"/>
      <marker id="2" x="0.017652" y="0.034890" z="0.112842" status="seen"/>
      <marker id="3" x="0.021771" y="-0.465454" z="-0.060784" status="filled"/>
      <marker id="4" status="missing"/>
      <marker id="5" x="0.012151" y="-0.495935" z="-0.060782" status="filled"/>
      <marker id="6" x="0.005477" y="0.068062" z="0.129908" status="filled"/>
      <marker id="7" x="0.005875" y="-0.518656" z="-0.166440" status="seen"/>
      <marker id="8" x="0.000196" y="0.070501" z="0.129909" status="filled"/>
      <marker id="9" x="0.000137" y="-0.524987" z="-0.010217" status="seen"/>
      <marker id="10" x="-0.004672" y="0.066213" z="0.142777" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.010920" y="0.055079" z="0.142778" status="filled"/>
      <marker id="13" x="-0.013569" y="-0.497328" z="-0.056536" status="seen"/>
      <marker id="14" x="-0.019282" y="0.034783" z="0.129190" status="seen"/>
      <marker id="15" x="-0.021189" y="-0.464503" z="-0.068948" status="seen"/>
      <marker id="16" x="-0.046255" y="-0.231913" z="0.026651" status="seen"/>
      <marker id="17" x="0.000493" y="-0.685347" z="-0.325084" status="seen"/>
    </frame>
    <frame id="3">
      <marker id="1" x="0.053382" y="-0.213397" z="0.063743" status="seen"/>
      <marker id="2" x="0.024274" y="0.041664" z="0.151806" status="seen"/>
      <marker id="3" x="0.028633" y="-0.436337" z="-0.010956" status="filled"/>
      <marker id="4" status="missing"/>
      <marker id="5" x="0.016215" y="-0.465218" z="-0.010955" status="filled"/>
      <marker id="6" x="0.007115" y="0.077204" z="0.167759" status="filled"/>
      <marker id="7" x="0.007688" y="-0.487593" z="-0.115775" status="seen"/>
      <marker id="8" x="0.000438" y="0.080204" z="0.167759" status="filled"/>
      <marker id="9" x="0.000231" y="-0.494202" z="0.039720" status="seen"/>
      <marker id="10" x="-0.006290" y="0.076414" z="0.183742" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.015194" y="0.064245" z="0.183744" status="filled"/>
      <marker id="13" x="-0.017454" y="-0.466873" z="-0.000668" status="seen"/>
      <marker id="14" x="-0.026440" y="0.042081" z="0.171149" status="seen"/>
      <marker id="15" x="-0.027821" y="-0.434538" z="-0.013375" status="seen"/>
      <marker id="16" x="-0.055613" y="-0.213871" z="0.075042" status="seen"/>
      <marker id="17" x="0.000547" y="-0.639577" z="-0.303099" status="seen"/>
    </frame>
    <frame id="4">
      <marker id="1" x="0.063101" y="-0.178471" z="0.119622" status="seen"/>
      <marker id="2" x="0.031873" y="0.051070" z="0.197155" status="seen"/>
      <marker id="3" x="0.036035" y="-0.375625" z="0.058199" status="filled"/>
      <marker id="4" status="missing"/>
      <marker id="5" x="0.020760" y="-0.401240" z="0.058199" status="filled"/>
      <marker id="6" x="0.008972" y="0.089083" z="0.210065" status="filled"/>
      <marker id="7" x="0.009504" y="-0.422879" z="-0.048597" status="seen"/>
      <marker id="8" x="0.000579" y="0.092817" z="0.210065" status="filled"/>
      <marker id="9" x="0.000290" y="-0.428810" z="0.106744" status="seen"/>
      <marker id="10" x="-0.008381" y="0.088723" z="0.230447" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.020037" y="0.075176" z="0.230449" status="filled"/>
      <marker id="13" x="-0.021842" y="-0.403572" z="0.074785" status="seen"/>
      <marker id="14" x="-0.034108" y="0.051407" z="0.218678" status="seen"/>
      <marker id="15" x="-0.035567" y="-0.373601" z="0.062318" status="seen"/>
      <marker id="16" x="-0.064799" y="-0.178841" z="0.135978" status="seen"/>
      <marker id="17" x="0.000498" y="-0.545836" z="-0.259249" status="seen"/>
    </frame>
    <frame id="5">
      <marker id="1" x="0.070039" y="-0.134425" z="0.171085" status="seen"/>
      <marker id="2" x="0.038852" y="0.059923" z="0.234881" status="seen"/>
      <marker id="3" x="0.041940" y="-0.295243" z="0.127207" status="filled"/>
      <marker id="4" status="missing"/>
      <marker id="5" x="0.024304" y="-0.318725" z="0.127207" status="filled"/>
      <marker id="6" x="0.011028" y="0.099346" z="0.248579" status="filled"/>
      <marker id="7" x="0.010882" y="-0.337525" z="0.020690" status="seen"/>
      <marker id="8" x="0.000575" y="0.102054" z="0.248579" status="filled"/>
      <marker id="9" x="-0.000046" y="-0.340553" z="0.175622" status="seen"/>
      <marker id="10" x="-0.009736" y="0.097793" z="0.271381" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.024003" y="0.082285" z="0.271383" status="filled"/>
      <marker id="13" x="-0.025236" y="-0.319458" z="0.148115" status="seen"/>
      <marker id="14" x="-0.040731" y="0.058923" z="0.261490" status="seen"/>
      <marker id="15" x="-0.041885" y="-0.293950" z="0.139849" status="seen"/>
      <marker id="16" x="-0.071965" y="-0.134679" z="0.191420" status="seen"/>
      <marker id="17" x="0.000281" y="-0.425853" z="-0.201531" status="seen"/>
    </frame>
  </unit>
  <unit from="6" to="2" method="dtw-medoid" frames="5" instances="2" used="2" representative="v02_woth_1">
    <instance participant="P01" take="v02_woth" k="1" source_start="16" source_end="20" file="results/P01/vtu/6-2/v02_woth_1.xml" seen_fraction="0.941176" used="true" dtw_cost="0.055935"/>
    <instance participant="P01" take="w_wash_1" k="1" source_start="16" source_end="19" file="results/P01/vtu/6-2/w_wash_1_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.055935"/>
    <frame id="0">
      <marker id="1" x="0.128487" y="-0.037832" z="0.349630" status="seen"/>
      <marker id="2" x="0.080870" y="0.027822" z="0.327636" status="filled"/>
      <marker id="3" x="0.086165" y="-0.096459" z="0.674913" status="filled"/>
      <marker id="4" x="0.048976" y="0.043220" z="0.327637" status="filled"/>
      <marker id="5" x="0.044772" y="-0.112920" z="0.674915" status="filled"/>
      <marker id="6" x="0.021845" y="0.053159" z="0.313007" status="filled"/>
      <marker id="7" x="0.020856" y="-0.125434" z="-0.104677" status="seen"/>
      <marker id="8" x="0.000190" y="0.053373" z="0.313007" status="filled"/>
      <marker id="9" x="0.002200" y="-0.127198" z="0.402457" status="filled"/>
      <marker id="10" x="-0.021021" y="0.052533" z="0.354977" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.048425" y="0.043563" z="0.354977" status="filled"/>
      <marker id="13" x="-0.049338" y="-0.114861" z="0.341990" status="filled"/>
      <marker id="14" x="-0.081030" y="0.027192" z="0.380702" status="seen"/>
      <marker id="15" x="-0.081788" y="-0.096909" z="0.343172" status="seen"/>
      <marker id="16" x="-0.126027" y="-0.039393" z="0.389970" status="seen"/>
      <marker id="17" x="0.000218" y="-0.137725" z="-0.060346" status="seen"/>
    </frame>
    <frame id="1">
      <marker id="1" x="0.133074" y="-0.073293" z="0.341706" status="seen"/>
      <marker id="2" x="0.082247" y="0.028071" z="0.332813" status="filled"/>
      <marker id="3" x="0.087693" y="-0.164411" z="0.657353" status="filled"/>
      <marker id="4" x="0.049272" y="0.047466" z="0.332815" status="filled"/>
      <marker id="5" x="0.045601" y="-0.185601" z="0.657353" status="filled"/>
      <marker id="6" x="0.021988" y="0.057585" z="0.322422" status="filled"/>
      <marker id="7" x="0.020690" y="-0.201367" z="-0.124535" status="seen"/>
      <marker id="8" x="0.000442" y="0.058777" z="0.322422" status="filled"/>
      <marker id="9" x="0.002427" y="-0.203666" z="0.384897" status="filled"/>
      <marker id="10" x="-0.020657" y="0.056656" z="0.364575" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.048876" y="0.047478" z="0.364575" status="filled"/>
      <marker id="13" x="-0.050473" y="-0.187504" z="0.322074" status="filled"/>
      <marker id="14" x="-0.082303" y="0.030457" z="0.386432" status="seen"/>
      <marker id="15" x="-0.083185" y="-0.165554" z="0.319056" status="seen"/>
      <marker id="16" x="-0.130085" y="-0.073828" z="0.379137" status="seen"/>
      <marker id="17" x="0.000088" y="-0.238343" z="-0.108289" status="seen"/>
    </frame>
    <frame id="2">
      <marker id="1" x="0.123847" y="-0.127414" z="0.288827" status="seen"/>
      <marker id="2" x="0.073553" y="0.031597" z="0.302952" status="filled"/>
      <marker id="3" x="0.079465" y="-0.271793" z="0.592743" status="filled"/>
      <marker id="4" x="0.044232" y="0.051468" z="0.302953" status="filled"/>
      <marker id="5" x="0.040900" y="-0.295610" z="0.592745" status="filled"/>
      <marker id="6" x="0.019836" y="0.063976" z="0.296292" status="filled"/>
      <marker id="7" x="0.019108" y="-0.313539" z="-0.194633" status="seen"/>
      <marker id="8" x="0.000356" y="0.065343" z="0.296292" status="filled"/>
      <marker id="9" x="0.001465" y="-0.319654" z="0.320287" status="filled"/>
      <marker id="10" x="-0.018969" y="0.062246" z="0.333058" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.043970" y="0.051064" z="0.333058" status="filled"/>
      <marker id="13" x="-0.044648" y="-0.297233" z="0.225963" status="filled"/>
      <marker id="14" x="-0.073709" y="0.032757" z="0.349792" status="seen"/>
      <marker id="15" x="-0.075109" y="-0.269164" z="0.237627" status="seen"/>
      <marker id="16" x="-0.120992" y="-0.128823" z="0.319805" status="seen"/>
      <marker id="17" x="0.000100" y="-0.393701" z="-0.177310" status="seen"/>
    </frame>
    <frame id="3">
      <marker id="1" x="0.099565" y="-0.188449" z="0.189908" status="seen"/>
      <marker id="2" x="0.055136" y="0.033365" z="0.229491" status="filled"/>
      <marker id="3" x="0.061888" y="-0.385085" z="0.422192" status="seen"/>
      <marker id="4" x="0.033400" y="0.054301" z="0.229492" status="filled"/>
      <marker id="5" x="0.030494" y="-0.415252" z="0.560440" status="filled"/>
      <marker id="6" x="0.015130" y="0.066810" z="0.231595" status="filled"/>
      <marker id="7" x="0.014504" y="-0.436211" z="-0.308927" status="seen"/>
      <marker id="8" x="0.000293" y="0.070129" z="0.231595" status="filled"/>
      <marker id="9" x="0.001608" y="-0.441388" z="0.287982" status="filled"/>
      <marker id="10" x="-0.013951" y="0.065775" z="0.259644" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.033327" y="0.053892" z="0.259644" status="filled"/>
      <marker id="13" x="-0.034302" y="-0.415681" z="0.101561" status="filled"/>
      <marker id="14" x="-0.055272" y="0.034096" z="0.269068" status="seen"/>
      <marker id="15" x="-0.056878" y="-0.384373" z="0.108799" status="seen"/>
      <marker id="16" x="-0.097776" y="-0.190409" z="0.207270" status="seen"/>
      <marker id="17" x="0.000335" y="-0.564663" z="-0.254850" status="seen"/>
    </frame>
    <frame id="4">
      <marker id="1" x="0.078591" y="-0.230033" z="0.101402" status="seen"/>
      <marker id="2" x="0.039182" y="0.030062" z="0.162587" status="filled"/>
      <marker id="3" x="0.045398" y="-0.462513" z="0.326677" status="seen"/>
      <marker id="4" x="0.023584" y="0.050945" z="0.162587" status="filled"/>
      <marker id="5" x="0.021621" y="-0.495228" z="0.468956" status="filled"/>
      <marker id="6" x="0.010807" y="0.063107" z="0.164522" status="filled"/>
      <marker id="7" x="0.010706" y="-0.517674" z="-0.406006" status="seen"/>
      <marker id="8" x="0.000023" y="0.065546" z="0.164522" status="filled"/>
      <marker id="9" x="0.001717" y="-0.524799" z="0.196498" status="filled"/>
      <marker id="10" x="-0.009555" y="0.062969" z="0.188151" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.023277" y="0.050332" z="0.188151" status="filled"/>
      <marker id="13" x="-0.024991" y="-0.496385" z="-0.005164" status="filled"/>
      <marker id="14" x="-0.038628" y="0.029579" z="0.188351" status="seen"/>
      <marker id="15" x="-0.040829" y="-0.461778" z="-0.006329" status="seen"/>
      <marker id="16" x="-0.075818" y="-0.231503" z="0.107127" status="seen"/>
      <marker id="17" x="0.000000" y="-0.681668" z="-0.309363" status="seen"/>
    </frame>
  </unit>
  <unit from="14" to="0" method="dtw-medoid" frames="17" instances="4" used="4" representative="v01_sash_1">
    <instance participant="P01" take="v01_sash" k="1" source_start="25" source_end="40" file="results/P01/vtu/14-0/v01_sash_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.022575"/>
    <instance participant="P01" take="v02_sosh" k="1" source_start="25" source_end="41" file="results/P01/vtu/14-0/v02_sosh_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.035835"/>
    <instance participant="P01" take="v05_seesh" k="1" source_start="24" source_end="40" file="results/P01/vtu/14-0/v05_seesh_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.025346"/>
    <instance participant="P01" take="w_wash_1" k="1" source_start="24" source_end="40" file="results/P01/vtu/14-0/w_wash_1_1.xml" seen_fraction="0.875433" used="true" dtw_cost="0.035110"/>
    <frame id="0">
      <marker id="1" x="0.049661" y="-0.095340" z="0.140188" status="seen"/>
      <marker id="2" x="0.026649" y="0.071364" z="0.204039" status="seen"/>
      <marker id="3" x="0.028879" y="-0.220861" z="0.114890" status="seen"/>
      <marker id="4" x="0.016157" y="0.095162" z="0.217813" status="filled"/>
      <marker id="5" x="0.017495" y="-0.238883" z="0.138953" status="seen"/>
      <marker id="6" x="0.007694" y="0.110578" z="0.217813" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000224" y="0.114790" z="0.217813" status="filled"/>
      <marker id="9" x="0.000564" y="-0.257616" z="0.205573" status="filled"/>
      <marker id="10" x="-0.006900" y="0.109919" z="0.228295" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.015447" y="0.093562" z="0.228295" status="filled"/>
      <marker id="13" x="-0.016713" y="-0.238994" z="0.132088" status="seen"/>
      <marker id="14" x="-0.027226" y="0.068590" z="0.206099" status="seen"/>
      <marker id="15" x="-0.028432" y="-0.218401" z="0.119880" status="seen"/>
      <marker id="16" x="-0.049709" y="-0.094803" z="0.145219" status="seen"/>
      <marker id="17" x="0.000282" y="-0.319124" z="-0.155828" status="seen"/>
    </frame>
    <frame id="1">
      <marker id="1" x="0.055906" y="-0.066661" z="0.180619" status="seen"/>
      <marker id="2" x="0.032327" y="0.068436" z="0.227878" status="seen"/>
      <marker id="3" x="0.033687" y="-0.165314" z="0.161657" status="seen"/>
      <marker id="4" x="0.019515" y="0.090391" z="0.239819" status="filled"/>
      <marker id="5" x="0.019959" y="-0.181841" z="0.180611" status="seen"/>
      <marker id="6" x="0.008583" y="0.106955" z="0.239819" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000373" y="0.110993" z="0.239817" status="filled"/>
      <marker id="9" x="0.000357" y="-0.197418" z="0.247422" status="filled"/>
      <marker id="10" x="-0.008683" y="0.105732" z="0.252299" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.019012" y="0.090033" z="0.252299" status="filled"/>
      <marker id="13" x="-0.020233" y="-0.184014" z="0.178146" status="seen"/>
      <marker id="14" x="-0.032457" y="0.067228" z="0.233390" status="seen"/>
      <marker id="15" x="-0.033052" y="-0.164691" z="0.166733" status="seen"/>
      <marker id="16" x="-0.056108" y="-0.067321" z="0.187479" status="seen"/>
      <marker id="17" x="0.000443" y="-0.237435" z="-0.117178" status="seen"/>
    </frame>
    <frame id="2">
      <marker id="1" x="0.054094" y="-0.046397" z="0.183586" status="seen"/>
      <marker id="2" x="0.031833" y="0.059856" z="0.222005" status="seen"/>
      <marker id="3" x="0.033428" y="-0.121592" z="0.174509" status="seen"/>
      <marker id="4" x="0.019262" y="0.078533" z="0.232777" status="filled"/>
      <marker id="5" x="0.019772" y="-0.135090" z="0.190668" status="seen"/>
      <marker id="6" x="0.009031" y="0.093020" z="0.232777" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000134" y="0.096492" z="0.232775" status="filled"/>
      <marker id="9" x="0.000461" y="-0.147667" z="0.254636" status="filled"/>
      <marker id="10" x="-0.008377" y="0.091786" z="0.241841" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.019083" y="0.078161" z="0.241841" status="filled"/>
      <marker id="13" x="-0.019754" y="-0.135826" z="0.186843" status="seen"/>
      <marker id="14" x="-0.032460" y="0.059499" z="0.227038" status="seen"/>
      <marker id="15" x="-0.032813" y="-0.120640" z="0.180143" status="seen"/>
      <marker id="16" x="-0.054078" y="-0.047095" z="0.190216" status="seen"/>
      <marker id="17" x="0.000243" y="-0.173461" z="-0.084849" status="seen"/>
    </frame>
    <frame id="3">
      <marker id="1" x="0.049071" y="-0.033347" z="0.171826" status="seen"/>
      <marker id="2" x="0.029323" y="0.045019" z="0.202408" status="seen"/>
      <marker id="3" x="0.030739" y="-0.089143" z="0.167473" status="seen"/>
      <marker id="4" x="0.017891" y="0.059906" z="0.210441" status="filled"/>
      <marker id="5" x="0.018624" y="-0.097836" z="0.181874" status="seen"/>
      <marker id="6" x="0.008168" y="0.070824" z="0.210441" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000035" y="0.072924" z="0.210439" status="filled"/>
      <marker id="9" x="0.000565" y="-0.107787" z="0.244554" status="filled"/>
      <marker id="10" x="-0.007360" y="0.069050" z="0.219693" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.017408" y="0.058338" z="0.219693" status="filled"/>
      <marker id="13" x="-0.017874" y="-0.098876" z="0.181628" status="seen"/>
      <marker id="14" x="-0.029981" y="0.043715" z="0.206596" status="seen"/>
      <marker id="15" x="-0.029890" y="-0.085312" z="0.172206" status="seen"/>
      <marker id="16" x="-0.048893" y="-0.033636" z="0.177265" status="seen"/>
      <marker id="17" x="0.000163" y="-0.123219" z="-0.059443" status="seen"/>
    </frame>
    <frame id="4">
      <marker id="1" x="0.042274" y="-0.023250" z="0.155131" status="seen"/>
      <marker id="2" x="0.026059" y="0.028023" z="0.177687" status="seen"/>
      <marker id="3" x="0.026975" y="-0.058709" z="0.156218" status="seen"/>
      <marker id="4" x="0.015702" y="0.037623" z="0.185023" status="filled"/>
      <marker id="5" x="0.016114" y="-0.066609" z="0.166923" status="seen"/>
      <marker id="6" x="0.007787" y="0.045644" z="0.185023" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000014" y="0.047720" z="0.185023" status="filled"/>
      <marker id="9" x="0.000573" y="-0.074339" z="0.230034" status="filled"/>
      <marker id="10" x="-0.006769" y="0.045066" z="0.192152" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.015720" y="0.037864" z="0.192152" status="filled"/>
      <marker id="13" x="-0.016037" y="-0.066994" z="0.166899" status="seen"/>
      <marker id="14" x="-0.026715" y="0.027572" z="0.181523" status="seen"/>
      <marker id="15" x="-0.026630" y="-0.057721" z="0.161016" status="seen"/>
      <marker id="16" x="-0.042249" y="-0.022738" z="0.160011" status="seen"/>
      <marker id="17" x="0.000246" y="-0.080061" z="-0.038342" status="seen"/>
    </frame>
    <frame id="5">
      <marker id="1" x="0.035380" y="-0.014430" z="0.135300" status="seen"/>
      <marker id="2" x="0.021865" y="0.016624" z="0.150908" status="seen"/>
      <marker id="3" x="0.023126" y="-0.035121" z="0.139589" status="seen"/>
      <marker id="4" x="0.013660" y="0.023136" z="0.157331" status="filled"/>
      <marker id="5" x="0.013577" y="-0.040194" z="0.147918" status="seen"/>
      <marker id="6" x="0.006703" y="0.027281" z="0.157331" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000011" y="0.029455" z="0.157331" status="filled"/>
      <marker id="9" x="0.000375" y="-0.047172" z="0.210626" status="filled"/>
      <marker id="10" x="-0.005585" y="0.027300" z="0.164351" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.013538" y="0.021614" z="0.164351" status="filled"/>
      <marker id="13" x="-0.013323" y="-0.040800" z="0.147687" status="seen"/>
      <marker id="14" x="-0.022667" y="0.016057" z="0.154497" status="seen"/>
      <marker id="15" x="-0.023167" y="-0.034016" z="0.143225" status="seen"/>
      <marker id="16" x="-0.035523" y="-0.013485" z="0.140119" status="seen"/>
      <marker id="17" x="0.000255" y="-0.046998" z="-0.021970" status="seen"/>
    </frame>
    <frame id="6">
      <marker id="1" x="0.028022" y="-0.007637" z="0.110342" status="seen"/>
      <marker id="2" x="0.017313" y="0.010525" z="0.121607" status="seen"/>
      <marker id="3" x="0.018805" y="-0.018732" z="0.115396" status="seen"/>
      <marker id="4" x="0.011116" y="0.014848" z="0.127906" status="filled"/>
      <marker id="5" x="0.010897" y="-0.021876" z="0.122683" status="seen"/>
      <marker id="6" x="0.005045" y="0.018566" z="0.127905" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000206" y="0.019151" z="0.127905" status="filled"/>
      <marker id="9" x="0.000354" y="-0.027385" z="0.183977" status="filled"/>
      <marker id="10" x="-0.004546" y="0.017892" z="0.132110" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.010859" y="0.013321" z="0.132110" status="filled"/>
      <marker id="13" x="-0.010842" y="-0.022662" z="0.123159" status="seen"/>
      <marker id="14" x="-0.018469" y="0.008539" z="0.123754" status="seen"/>
      <marker id="15" x="-0.018886" y="-0.017581" z="0.119484" status="seen"/>
      <marker id="16" x="-0.028053" y="-0.007631" z="0.114215" status="seen"/>
      <marker id="17" x="0.000075" y="-0.023973" z="-0.010761" status="seen"/>
    </frame>
    <frame id="7">
      <marker id="1" x="0.019819" y="-0.003463" z="0.079815" status="seen"/>
      <marker id="2" x="0.012197" y="0.007149" z="0.086984" status="seen"/>
      <marker id="3" x="0.013439" y="-0.009252" z="0.084216" status="seen"/>
      <marker id="4" x="0.007751" y="0.009359" z="0.091177" status="filled"/>
      <marker id="5" x="0.007731" y="-0.011125" z="0.090418" status="seen"/>
      <marker id="6" x="0.003668" y="0.012598" z="0.091176" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000089" y="0.012309" z="0.091176" status="filled"/>
      <marker id="9" x="0.000550" y="-0.013971" z="0.150559" status="filled"/>
      <marker id="10" x="-0.003448" y="0.011810" z="0.095427" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.007558" y="0.008166" z="0.095427" status="filled"/>
      <marker id="13" x="-0.008121" y="-0.011221" z="0.089683" status="seen"/>
      <marker id="14" x="-0.013125" y="0.004578" z="0.088373" status="seen"/>
      <marker id="15" x="-0.013106" y="-0.007237" z="0.087419" status="seen"/>
      <marker id="16" x="-0.020008" y="-0.003847" z="0.082127" status="seen"/>
      <marker id="17" x="0.000042" y="-0.009351" z="-0.003744" status="seen"/>
    </frame>
    <frame id="8">
      <marker id="1" x="0.011280" y="-0.001932" z="0.047205" status="seen"/>
      <marker id="2" x="0.007007" y="0.005035" z="0.051402" status="seen"/>
      <marker id="3" x="0.007575" y="-0.005168" z="0.050258" status="seen"/>
      <marker id="4" x="0.004381" y="0.005832" z="0.053600" status="filled"/>
      <marker id="5" x="0.004612" y="-0.005084" z="0.055214" status="seen"/>
      <marker id="6" x="0.002572" y="0.007729" z="0.053600" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000106" y="0.007167" z="0.053600" status="filled"/>
      <marker id="9" x="0.000231" y="-0.006598" z="0.114786" status="filled"/>
      <marker id="10" x="-0.002060" y="0.006962" z="0.056072" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.004460" y="0.004600" z="0.056072" status="filled"/>
      <marker id="13" x="-0.004863" y="-0.005124" z="0.052612" status="seen"/>
      <marker id="14" x="-0.007504" y="0.002544" z="0.050944" status="seen"/>
      <marker id="15" x="-0.007143" y="-0.002947" z="0.052317" status="seen"/>
      <marker id="16" x="-0.011745" y="-0.002014" z="0.048598" status="seen"/>
      <marker id="17" x="0.000009" y="-0.003136" z="-0.000304" status="seen"/>
    </frame>
    <frame id="9">
      <marker id="1" x="0.004697" y="-0.001603" z="0.021708" status="seen"/>
      <marker id="2" x="0.002811" y="0.002929" z="0.022795" status="seen"/>
      <marker id="3" x="0.003154" y="-0.002535" z="0.022964" status="seen"/>
      <marker id="4" x="0.001837" y="0.003114" z="0.024905" status="filled"/>
      <marker id="5" x="0.002025" y="-0.001693" z="0.026577" status="seen"/>
      <marker id="6" x="0.001663" y="0.004796" z="0.024904" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000126" y="0.003763" z="0.024904" status="filled"/>
      <marker id="9" x="0.000048" y="-0.002659" z="0.086068" status="filled"/>
      <marker id="10" x="-0.000878" y="0.003164" z="0.025591" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.001860" y="0.002014" z="0.025591" status="filled"/>
      <marker id="13" x="-0.002260" y="-0.001502" z="0.023075" status="seen"/>
      <marker id="14" x="-0.003357" y="0.001491" z="0.021121" status="seen"/>
      <marker id="15" x="-0.003110" y="-0.001686" z="0.024385" status="seen"/>
      <marker id="16" x="-0.005115" y="-0.001596" z="0.021603" status="seen"/>
      <marker id="17" x="-0.000017" y="-0.001424" z="0.000966" status="seen"/>
    </frame>
    <frame id="10">
      <marker id="1" x="0.001514" y="-0.001457" z="0.008195" status="seen"/>
      <marker id="2" x="0.000501" y="0.001002" z="0.006548" status="seen"/>
      <marker id="3" x="0.001162" y="-0.000385" z="0.008071" status="seen"/>
      <marker id="4" x="0.000464" y="0.001259" z="0.007572" status="filled"/>
      <marker id="5" x="0.000507" y="-0.000601" z="0.023833" status="filled"/>
      <marker id="6" x="0.000888" y="0.002761" z="0.007571" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000021" y="0.001830" z="0.007570" status="filled"/>
      <marker id="9" x="0.000388" y="-0.000077" z="0.070835" status="filled"/>
      <marker id="10" x="-0.000348" y="0.000977" z="0.010531" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.000219" y="-0.000119" z="0.010531" status="filled"/>
      <marker id="13" x="-0.000812" y="0.000788" z="0.006991" status="seen"/>
      <marker id="14" x="-0.001282" y="0.000893" z="0.005725" status="seen"/>
      <marker id="15" x="-0.001114" y="-0.000236" z="0.008456" status="seen"/>
      <marker id="16" x="-0.001686" y="-0.000755" z="0.006860" status="seen"/>
      <marker id="17" x="0.000038" y="-0.000273" z="0.000911" status="seen"/>
    </frame>
    <frame id="11">
      <marker id="1" x="0.000370" y="-0.001531" z="0.002044" status="seen"/>
      <marker id="2" x="-0.000122" y="0.000357" z="0.001536" status="seen"/>
      <marker id="3" x="0.000463" y="-0.000482" z="0.002562" status="seen"/>
      <marker id="4" x="0.000065" y="0.001131" z="0.000703" status="filled"/>
      <marker id="5" x="0.000192" y="-0.001000" z="0.039803" status="filled"/>
      <marker id="6" x="0.000333" y="0.001215" z="0.000703" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000121" y="0.000535" z="0.000701" status="filled"/>
      <marker id="9" x="0.000293" y="0.000270" z="0.065732" status="filled"/>
      <marker id="10" x="-0.000299" y="0.000693" z="0.003832" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000022" y="-0.000594" z="0.003832" status="filled"/>
      <marker id="13" x="0.000075" y="0.000834" z="0.001016" status="seen"/>
      <marker id="14" x="-0.000651" y="0.000068" z="0.000556" status="seen"/>
      <marker id="15" x="-0.000056" y="0.000374" z="0.002027" status="seen"/>
      <marker id="16" x="-0.000548" y="0.000231" z="0.001903" status="seen"/>
      <marker id="17" x="-0.000008" y="0.000012" z="0.000000" status="seen"/>
    </frame>
    <frame id="12">
      <marker id="1" x="-0.000114" y="-0.001114" z="-0.000490" status="seen"/>
      <marker id="2" x="-0.000386" y="0.000615" z="0.000342" status="seen"/>
      <marker id="3" x="0.000045" y="-0.000966" z="0.001799" status="seen"/>
      <marker id="4" x="-0.000063" y="0.001115" z="0.000205" status="filled"/>
      <marker id="5" x="0.000155" y="-0.000569" z="0.038226" status="filled"/>
      <marker id="6" x="0.000337" y="0.000250" z="0.000205" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000113" y="-0.000615" z="0.000205" status="filled"/>
      <marker id="9" x="0.000061" y="-0.000108" z="0.064155" status="filled"/>
      <marker id="10" x="-0.000237" y="0.000165" z="0.001645" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000101" y="-0.000955" z="0.001645" status="filled"/>
      <marker id="13" x="0.000331" y="0.000776" z="-0.001263" status="seen"/>
      <marker id="14" x="-0.000190" y="-0.000086" z="-0.000576" status="seen"/>
      <marker id="15" x="0.000170" y="0.000850" z="0.000128" status="seen"/>
      <marker id="16" x="-0.000323" y="0.000082" z="0.000277" status="seen"/>
      <marker id="17" x="-0.000050" y="-0.000063" z="0.000000" status="seen"/>
    </frame>
    <frame id="13">
      <marker id="1" x="-0.000024" y="-0.000639" z="-0.000157" status="seen"/>
      <marker id="2" x="-0.000360" y="0.001529" z="-0.000067" status="seen"/>
      <marker id="3" x="0.000057" y="-0.000273" z="0.001613" status="seen"/>
      <marker id="4" x="-0.000100" y="0.000752" z="-0.000009" status="filled"/>
      <marker id="5" x="0.000340" y="0.000322" z="0.037761" status="filled"/>
      <marker id="6" x="0.000114" y="0.000498" z="-0.000009" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000039" y="0.000471" z="-0.000009" status="filled"/>
      <marker id="9" x="0.000138" y="0.000748" z="0.063690" status="filled"/>
      <marker id="10" x="-0.000041" y="0.000447" z="-0.000511" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.000038" y="-0.001555" z="-0.000511" status="filled"/>
      <marker id="13" x="0.000208" y="0.000668" z="-0.001327" status="seen"/>
      <marker id="14" x="0.000173" y="0.000163" z="-0.000234" status="seen"/>
      <marker id="15" x="0.000030" y="0.001162" z="0.000344" status="seen"/>
      <marker id="16" x="-0.000181" y="0.000085" z="0.000877" status="seen"/>
      <marker id="17" x="-0.000104" y="-0.000289" z="0.000000" status="seen"/>
    </frame>
    <frame id="14">
      <marker id="1" x="0.000064" y="-0.000651" z="-0.000217" status="seen"/>
      <marker id="2" x="-0.000161" y="0.001242" z="0.000621" status="seen"/>
      <marker id="3" x="0.000273" y="-0.000520" z="0.001162" status="seen"/>
      <marker id="4" x="0.000068" y="0.000381" z="-0.000520" status="filled"/>
      <marker id="5" x="0.000195" y="0.000357" z="0.037829" status="filled"/>
      <marker id="6" x="0.000079" y="0.000537" z="-0.000520" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000225" y="0.000500" z="-0.000522" status="filled"/>
      <marker id="9" x="0.000284" y="0.000880" z="0.063758" status="filled"/>
      <marker id="10" x="-0.000015" y="0.000369" z="-0.000243" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.000078" y="-0.000531" z="-0.000243" status="filled"/>
      <marker id="13" x="0.000188" y="0.000976" z="-0.000690" status="seen"/>
      <marker id="14" x="0.000048" y="0.000015" z="-0.001051" status="seen"/>
      <marker id="15" x="0.000141" y="0.000211" z="-0.000727" status="seen"/>
      <marker id="16" x="-0.000108" y="0.000141" z="0.000450" status="seen"/>
      <marker id="17" x="-0.000023" y="0.000033" z="0.000000" status="seen"/>
    </frame>
    <frame id="15">
      <marker id="1" x="-0.000195" y="0.000296" z="-0.000407" status="seen"/>
      <marker id="2" x="-0.000460" y="0.000033" z="0.000959" status="seen"/>
      <marker id="3" x="-0.000174" y="-0.000427" z="-0.000066" status="seen"/>
      <marker id="4" x="-0.000225" y="0.000469" z="0.000239" status="filled"/>
      <marker id="5" x="0.000282" y="-0.000517" z="0.035470" status="filled"/>
      <marker id="6" x="0.000267" y="0.001135" z="0.000237" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000127" y="-0.000060" z="0.000237" status="filled"/>
      <marker id="9" x="0.000023" y="0.000912" z="0.063506" status="filled"/>
      <marker id="10" x="0.000121" y="-0.000143" z="-0.000856" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000058" y="-0.001009" z="-0.000856" status="filled"/>
      <marker id="13" x="-0.000076" y="0.000385" z="-0.000602" status="seen"/>
      <marker id="14" x="-0.000254" y="0.000166" z="-0.000690" status="seen"/>
      <marker id="15" x="-0.000011" y="0.000496" z="-0.000100" status="seen"/>
      <marker id="16" x="-0.000258" y="-0.000723" z="0.000313" status="seen"/>
      <marker id="17" x="-0.000012" y="0.000018" z="0.000000" status="seen"/>
    </frame>
    <frame id="16">
      <marker id="1" x="0.000117" y="-0.000863" z="-0.000317" status="seen"/>
      <marker id="2" x="-0.000123" y="0.001490" z="0.000051" status="seen"/>
      <marker id="3" x="-0.000199" y="-0.001178" z="-0.000400" status="seen"/>
      <marker id="4" x="-0.000114" y="0.001324" z="0.000507" status="filled"/>
      <marker id="5" x="0.000200" y="0.000833" z="0.002265" status="seen"/>
      <marker id="6" x="0.000187" y="0.001676" z="0.000507" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000124" y="0.000361" z="0.000507" status="filled"/>
      <marker id="9" x="0.000076" y="0.000719" z="0.061897" status="filled"/>
      <marker id="10" x="-0.000348" y="0.000524" z="0.001235" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.000093" y="-0.000814" z="0.001235" status="filled"/>
      <marker id="13" x="0.000329" y="0.000920" z="-0.000826" status="seen"/>
      <marker id="14" x="-0.000099" y="0.000856" z="-0.000490" status="seen"/>
      <marker id="15" x="0.000252" y="0.000599" z="-0.000025" status="seen"/>
      <marker id="16" x="-0.000370" y="-0.000235" z="-0.000432" status="seen"/>
      <marker id="17" x="-0.000187" y="0.000284" z="0.000000" status="seen"/>
    </frame>
  </unit>
  <unit from="19" to="0" method="dtw-medoid" frames="16" instances="4" used="4" representative="v01_cab_1">
    <instance participant="P01" take="v01_cab" k="1" source_start="25" source_end="40" file="results/P01/vtu/19-0/v01_cab_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.009782"/>
    <instance participant="P01" take="w_antidisestablishmentarianism_1" k="1" source_start="79" source_end="94" file="results/P01/vtu/19-0/w_antidisestablishmentarianism_1_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.009818"/>
    <instance participant="P01" take="w_antidisestablishmentarianism_2" k="1" source_start="83" source_end="98" file="results/P01/vtu/19-0/w_antidisestablishmentarianism_2_1.xml" seen_fraction="0.941176" used="true" dtw_cost="0.018447"/>
    <instance participant="P01" take="w_map_1" k="1" source_start="23" source_end="39" file="results/P01/vtu/19-0/w_map_1_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.010873"/>
    <frame id="0">
      <marker id="1" x="-0.018067" y="-0.060981" z="-0.091132" status="seen"/>
      <marker id="2" x="-0.020800" y="-0.079683" z="0.045682" status="seen"/>
      <marker id="3" x="-0.018910" y="-0.048784" z="-0.033618" status="seen"/>
      <marker id="4" x="-0.014101" y="-0.082337" z="0.063966" status="filled"/>
      <marker id="5" x="-0.013671" y="-0.048884" z="-0.021551" status="seen"/>
      <marker id="6" x="-0.006402" y="-0.080916" z="0.063968" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000348" y="-0.080709" z="0.063966" status="filled"/>
      <marker id="9" x="0.000312" y="-0.050007" z="0.051241" status="filled"/>
      <marker id="10" x="0.008107" y="-0.081613" z="0.066776" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.014560" y="-0.079542" z="0.066778" status="filled"/>
      <marker id="13" x="0.012395" y="-0.048846" z="-0.018120" status="seen"/>
      <marker id="14" x="0.020405" y="-0.079492" z="0.044742" status="seen"/>
      <marker id="15" x="0.019076" y="-0.047371" z="-0.035753" status="seen"/>
      <marker id="16" x="0.017735" y="-0.061016" z="-0.094398" status="seen"/>
      <marker id="17" x="0.000280" y="-0.297817" z="-0.145962" status="seen"/>
    </frame>
    <frame id="1">
      <marker id="1" x="-0.011802" y="-0.040034" z="-0.056722" status="seen"/>
      <marker id="2" x="-0.013851" y="-0.058176" z="0.061320" status="seen"/>
      <marker id="3" x="-0.013137" y="-0.027216" z="0.007531" status="seen"/>
      <marker id="4" x="-0.009492" y="-0.059813" z="0.070894" status="filled"/>
      <marker id="5" x="-0.009341" y="-0.027939" z="0.017424" status="seen"/>
      <marker id="6" x="-0.005041" y="-0.060732" z="0.070896" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000183" y="-0.059888" z="0.070896" status="filled"/>
      <marker id="9" x="-0.000219" y="-0.029454" z="0.086115" status="filled"/>
      <marker id="10" x="0.005010" y="-0.060551" z="0.073075" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.009750" y="-0.058436" z="0.073077" status="filled"/>
      <marker id="13" x="0.008348" y="-0.029519" z="0.020104" status="seen"/>
      <marker id="14" x="0.014673" y="-0.059313" z="0.060326" status="seen"/>
      <marker id="15" x="0.013149" y="-0.025663" z="0.007496" status="seen"/>
      <marker id="16" x="0.011774" y="-0.040274" z="-0.059368" status="seen"/>
      <marker id="17" x="0.000290" y="-0.193020" z="-0.093766" status="seen"/>
    </frame>
    <frame id="2">
      <marker id="1" x="-0.007303" y="-0.026127" z="-0.034261" status="seen"/>
      <marker id="2" x="-0.009128" y="-0.043620" z="0.067404" status="seen"/>
      <marker id="3" x="-0.008270" y="-0.009858" z="0.033134" status="seen"/>
      <marker id="4" x="-0.006406" y="-0.043648" z="0.073468" status="filled"/>
      <marker id="5" x="-0.005977" y="-0.012840" z="0.040263" status="seen"/>
      <marker id="6" x="-0.002669" y="-0.043149" z="0.073470" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000020" y="-0.043916" z="0.073468" status="filled"/>
      <marker id="9" x="0.000254" y="-0.014106" z="0.108012" status="filled"/>
      <marker id="10" x="0.003922" y="-0.043522" z="0.078735" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.006803" y="-0.043476" z="0.078735" status="filled"/>
      <marker id="13" x="0.005125" y="-0.012991" z="0.042095" status="seen"/>
      <marker id="14" x="0.009955" y="-0.043365" z="0.067023" status="seen"/>
      <marker id="15" x="0.009230" y="-0.009785" z="0.036653" status="seen"/>
      <marker id="16" x="0.007282" y="-0.025270" z="-0.036406" status="seen"/>
      <marker id="17" x="0.000239" y="-0.126561" z="-0.061817" status="seen"/>
    </frame>
    <frame id="3">
      <marker id="1" x="-0.005206" y="-0.022586" z="-0.022379" status="seen"/>
      <marker id="2" x="-0.005700" y="-0.018018" z="-0.007638" status="seen"/>
      <marker id="3" x="-0.004830" y="-0.031006" z="-0.031416" status="seen"/>
      <marker id="4" x="-0.003530" y="-0.018570" z="-0.000675" status="filled"/>
      <marker id="5" x="-0.003420" y="-0.032077" z="-0.021479" status="seen"/>
      <marker id="6" x="-0.001657" y="-0.017474" z="-0.000673" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000111" y="-0.017091" z="-0.000673" status="filled"/>
      <marker id="9" x="0.000620" y="-0.034648" z="0.047180" status="filled"/>
      <marker id="10" x="0.002012" y="-0.017368" z="0.000509" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.003783" y="-0.017697" z="0.000509" status="filled"/>
      <marker id="13" x="0.002061" y="-0.032696" z="-0.021318" status="seen"/>
      <marker id="14" x="0.005934" y="-0.019692" z="-0.010739" status="seen"/>
      <marker id="15" x="0.005456" y="-0.029366" z="-0.031138" status="seen"/>
      <marker id="16" x="0.005066" y="-0.022664" z="-0.023689" status="seen"/>
      <marker id="17" x="0.000198" y="-0.081058" z="-0.040791" status="seen"/>
    </frame>
    <frame id="4">
      <marker id="1" x="-0.003749" y="-0.017714" z="-0.015432" status="seen"/>
      <marker id="2" x="-0.003262" y="-0.001586" z="-0.005087" status="seen"/>
      <marker id="3" x="-0.003521" y="-0.036496" z="-0.018610" status="seen"/>
      <marker id="4" x="-0.002336" y="-0.001041" z="0.000316" status="filled"/>
      <marker id="5" x="-0.002678" y="-0.038078" z="-0.011761" status="seen"/>
      <marker id="6" x="-0.001260" y="0.001143" z="0.000316" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000073" y="0.000529" z="0.000316" status="filled"/>
      <marker id="9" x="-0.000362" y="-0.041154" z="0.054052" status="filled"/>
      <marker id="10" x="0.001139" y="-0.000730" z="0.001384" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.002877" y="0.001519" z="0.001384" status="filled"/>
      <marker id="13" x="0.001333" y="-0.039855" z="-0.010993" status="seen"/>
      <marker id="14" x="0.003257" y="0.000083" z="-0.007250" status="seen"/>
      <marker id="15" x="0.003053" y="-0.037720" z="-0.017456" status="seen"/>
      <marker id="16" x="0.003691" y="-0.020029" z="-0.015019" status="seen"/>
      <marker id="17" x="0.000244" y="-0.049648" z="-0.023197" status="seen"/>
    </frame>
    <frame id="5">
      <marker id="1" x="-0.002866" y="-0.008488" z="-0.008356" status="seen"/>
      <marker id="2" x="-0.002238" y="-0.001730" z="-0.001912" status="seen"/>
      <marker id="3" x="-0.001856" y="-0.018359" z="-0.010399" status="seen"/>
      <marker id="4" x="-0.001555" y="-0.002210" z="0.000763" status="filled"/>
      <marker id="5" x="-0.001752" y="-0.017262" z="-0.004506" status="seen"/>
      <marker id="6" x="-0.000776" y="0.000701" z="0.000765" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000319" y="-0.000599" z="0.000765" status="filled"/>
      <marker id="9" x="-0.000054" y="-0.018678" z="0.060157" status="filled"/>
      <marker id="10" x="0.000396" y="0.000053" z="0.000599" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.001680" y="0.000853" z="0.000600" status="filled"/>
      <marker id="13" x="0.000926" y="-0.018063" z="-0.004357" status="seen"/>
      <marker id="14" x="0.002781" y="-0.001102" z="-0.006435" status="seen"/>
      <marker id="15" x="0.002000" y="-0.016221" z="-0.010044" status="seen"/>
      <marker id="16" x="0.002605" y="-0.009800" z="-0.009692" status="seen"/>
      <marker id="17" x="0.000279" y="-0.024891" z="-0.011086" status="seen"/>
    </frame>
    <frame id="6">
      <marker id="1" x="-0.001369" y="-0.004575" z="-0.004300" status="seen"/>
      <marker id="2" x="-0.002045" y="-0.000019" z="-0.000285" status="seen"/>
      <marker id="3" x="-0.001074" y="-0.007250" z="-0.004775" status="seen"/>
      <marker id="4" x="-0.000424" y="-0.000987" z="-0.000144" status="filled"/>
      <marker id="5" x="-0.000945" y="-0.006227" z="-0.003822" status="seen"/>
      <marker id="6" x="-0.000423" y="-0.000083" z="-0.000144" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000179" y="-0.000605" z="-0.000144" status="filled"/>
      <marker id="9" x="0.000175" y="-0.008373" z="0.063856" status="filled"/>
      <marker id="10" x="0.000431" y="-0.000802" z="0.001069" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000695" y="0.001184" z="0.001070" status="filled"/>
      <marker id="13" x="-0.000166" y="-0.007202" z="0.000842" status="seen"/>
      <marker id="14" x="0.001896" y="-0.001650" z="-0.002295" status="seen"/>
      <marker id="15" x="0.000778" y="-0.006037" z="-0.003393" status="seen"/>
      <marker id="16" x="0.001422" y="-0.004986" z="-0.002967" status="seen"/>
      <marker id="17" x="-0.000216" y="-0.010741" z="-0.004820" status="seen"/>
    </frame>
    <frame id="7">
      <marker id="1" x="-0.000801" y="-0.001971" z="-0.002743" status="seen"/>
      <marker id="2" x="-0.000854" y="0.000977" z="-0.001463" status="seen"/>
      <marker id="3" x="-0.000060" y="-0.002432" z="-0.000940" status="seen"/>
      <marker id="4" x="-0.000174" y="-0.001098" z="-0.000475" status="filled"/>
      <marker id="5" x="-0.000604" y="-0.002843" z="0.034897" status="filled"/>
      <marker id="6" x="-0.000471" y="-0.001680" z="-0.000473" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="-0.000003" y="0.000273" z="-0.000475" status="filled"/>
      <marker id="9" x="0.000075" y="-0.002891" z="0.062862" status="filled"/>
      <marker id="10" x="0.000278" y="-0.000528" z="0.000081" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000406" y="-0.000379" z="0.000083" status="filled"/>
      <marker id="13" x="-0.000813" y="-0.003307" z="0.003287" status="seen"/>
      <marker id="14" x="0.000682" y="-0.000480" z="-0.001911" status="seen"/>
      <marker id="15" x="0.001148" y="-0.001055" z="-0.000438" status="seen"/>
      <marker id="16" x="0.000514" y="-0.001804" z="-0.000757" status="seen"/>
      <marker id="17" x="-0.000027" y="-0.003515" z="-0.000787" status="seen"/>
    </frame>
    <frame id="8">
      <marker id="1" x="0.000043" y="-0.000248" z="-0.000663" status="seen"/>
      <marker id="2" x="-0.000165" y="0.000876" z="-0.000415" status="seen"/>
      <marker id="3" x="0.000234" y="-0.000815" z="-0.000007" status="seen"/>
      <marker id="4" x="-0.000071" y="0.000518" z="0.001120" status="filled"/>
      <marker id="5" x="-0.000486" y="-0.001329" z="0.036989" status="filled"/>
      <marker id="6" x="-0.000304" y="-0.000398" z="0.001120" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000057" y="0.000824" z="0.001120" status="filled"/>
      <marker id="9" x="0.000070" y="-0.000183" z="0.064952" status="filled"/>
      <marker id="10" x="0.000393" y="-0.000792" z="0.001789" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.000058" y="0.000959" z="0.001790" status="filled"/>
      <marker id="13" x="-0.000554" y="-0.000008" z="0.004013" status="seen"/>
      <marker id="14" x="0.000866" y="-0.000172" z="-0.002407" status="seen"/>
      <marker id="15" x="0.000532" y="0.001006" z="0.001248" status="seen"/>
      <marker id="16" x="0.000331" y="0.000316" z="-0.000476" status="seen"/>
      <marker id="17" x="-0.000152" y="-0.001116" z="0.000000" status="seen"/>
    </frame>
    <frame id="9">
      <marker id="1" x="0.000162" y="-0.000176" z="-0.000562" status="seen"/>
      <marker id="2" x="-0.000031" y="0.000383" z="-0.000735" status="seen"/>
      <marker id="3" x="0.000354" y="0.000160" z="0.000213" status="seen"/>
      <marker id="4" x="0.000092" y="-0.000112" z="0.000921" status="filled"/>
      <marker id="5" x="0.000041" y="0.000034" z="0.038132" status="filled"/>
      <marker id="6" x="0.000084" y="-0.000241" z="0.000923" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000032" y="-0.000120" z="0.000923" status="filled"/>
      <marker id="9" x="0.000239" y="0.000636" z="0.066097" status="filled"/>
      <marker id="10" x="0.000234" y="0.000292" z="0.000886" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000096" y="0.000262" z="0.000886" status="filled"/>
      <marker id="13" x="-0.000417" y="-0.000110" z="0.003703" status="seen"/>
      <marker id="14" x="0.000529" y="-0.000972" z="-0.000833" status="seen"/>
      <marker id="15" x="0.000055" y="0.000703" z="0.000954" status="seen"/>
      <marker id="16" x="-0.000051" y="-0.000997" z="-0.000077" status="seen"/>
      <marker id="17" x="0.000061" y="-0.000436" z="0.000000" status="seen"/>
    </frame>
    <frame id="10">
      <marker id="1" x="0.000299" y="-0.000503" z="-0.000385" status="seen"/>
      <marker id="2" x="0.000333" y="0.000644" z="-0.000481" status="seen"/>
      <marker id="3" x="0.000247" y="0.000203" z="0.001062" status="seen"/>
      <marker id="4" x="-0.000117" y="-0.000606" z="-0.001518" status="filled"/>
      <marker id="5" x="0.000185" y="0.000499" z="0.037313" status="filled"/>
      <marker id="6" x="0.000088" y="-0.000383" z="-0.001517" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000362" y="0.000670" z="-0.001518" status="filled"/>
      <marker id="9" x="0.000127" y="0.000943" z="0.065276" status="filled"/>
      <marker id="10" x="0.000164" y="0.000184" z="0.000306" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000095" y="0.001788" z="0.000306" status="filled"/>
      <marker id="13" x="-0.000278" y="-0.000332" z="0.004096" status="seen"/>
      <marker id="14" x="0.000438" y="-0.000924" z="-0.001372" status="seen"/>
      <marker id="15" x="0.000088" y="0.000207" z="0.000993" status="seen"/>
      <marker id="16" x="0.000137" y="-0.000721" z="0.000432" status="seen"/>
      <marker id="17" x="-0.000026" y="0.000038" z="0.000000" status="seen"/>
    </frame>
    <frame id="11">
      <marker id="1" x="0.000129" y="-0.000140" z="-0.000709" status="seen"/>
      <marker id="2" x="0.000468" y="0.000395" z="-0.000544" status="seen"/>
      <marker id="3" x="0.000450" y="0.000562" z="0.000273" status="seen"/>
      <marker id="4" x="-0.000126" y="-0.000662" z="-0.000930" status="filled"/>
      <marker id="5" x="-0.000148" y="-0.000538" z="0.037036" status="filled"/>
      <marker id="6" x="-0.000335" y="-0.000149" z="-0.000928" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000259" y="-0.000785" z="-0.000928" status="filled"/>
      <marker id="9" x="-0.000081" y="-0.000081" z="0.064999" status="filled"/>
      <marker id="10" x="0.000280" y="-0.000158" z="0.000798" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.000031" y="0.000950" z="0.000799" status="filled"/>
      <marker id="13" x="-0.001019" y="0.000000" z="0.004334" status="seen"/>
      <marker id="14" x="0.000578" y="0.000652" z="-0.001215" status="seen"/>
      <marker id="15" x="-0.000175" y="-0.000171" z="0.000909" status="seen"/>
      <marker id="16" x="0.000035" y="-0.000200" z="-0.000151" status="seen"/>
      <marker id="17" x="-0.000026" y="0.000038" z="0.000000" status="seen"/>
    </frame>
    <frame id="12">
      <marker id="1" x="0.000273" y="-0.000732" z="-0.000187" status="seen"/>
      <marker id="2" x="0.000441" y="-0.000293" z="0.000159" status="seen"/>
      <marker id="3" x="-0.000162" y="0.000101" z="0.000884" status="seen"/>
      <marker id="4" x="0.000083" y="-0.000239" z="-0.000975" status="filled"/>
      <marker id="5" x="0.000189" y="-0.000504" z="0.001117" status="seen"/>
      <marker id="6" x="-0.000202" y="-0.000432" z="-0.000975" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000225" y="-0.000240" z="-0.000975" status="filled"/>
      <marker id="9" x="0.000158" y="0.001051" z="0.066103" status="filled"/>
      <marker id="10" x="-0.000038" y="-0.000158" z="-0.000623" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000001" y="0.000000" z="-0.000621" status="filled"/>
      <marker id="13" x="-0.000732" y="0.000533" z="0.003817" status="seen"/>
      <marker id="14" x="0.000080" y="-0.001017" z="-0.000693" status="seen"/>
      <marker id="15" x="0.000147" y="0.000086" z="-0.000345" status="seen"/>
      <marker id="16" x="0.000263" y="-0.000241" z="0.000366" status="seen"/>
      <marker id="17" x="0.000061" y="-0.000436" z="0.000000" status="seen"/>
    </frame>
    <frame id="13">
      <marker id="1" x="0.000181" y="-0.000277" z="-0.000266" status="seen"/>
      <marker id="2" x="0.000113" y="-0.000207" z="-0.001192" status="seen"/>
      <marker id="3" x="0.000433" y="0.000160" z="-0.000008" status="seen"/>
      <marker id="4" x="0.000279" y="-0.000795" z="0.000651" status="filled"/>
      <marker id="5" x="-0.000052" y="0.000124" z="0.036762" status="filled"/>
      <marker id="6" x="0.000097" y="0.000053" z="0.000653" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000202" y="-0.000364" z="0.000653" status="filled"/>
      <marker id="9" x="-0.000097" y="-0.000118" z="0.064724" status="filled"/>
      <marker id="10" x="0.000001" y="0.000000" z="0.000981" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000089" y="0.000262" z="0.000981" status="filled"/>
      <marker id="13" x="-0.000891" y="-0.000388" z="0.003182" status="seen"/>
      <marker id="14" x="0.000565" y="-0.000240" z="-0.002259" status="seen"/>
      <marker id="15" x="-0.000006" y="0.000000" z="0.000748" status="seen"/>
      <marker id="16" x="-0.000032" y="-0.000997" z="0.000099" status="seen"/>
      <marker id="17" x="0.000000" y="0.000000" z="0.000000" status="seen"/>
    </frame>
    <frame id="14">
      <marker id="1" x="0.000038" y="0.000227" z="-0.000104" status="seen"/>
      <marker id="2" x="0.000058" y="0.000016" z="-0.000722" status="seen"/>
      <marker id="3" x="0.000106" y="-0.000077" z="0.000558" status="seen"/>
      <marker id="4" x="0.000056" y="0.001193" z="-0.000246" status="filled"/>
      <marker id="5" x="-0.000013" y="0.000068" z="0.037839" status="filled"/>
      <marker id="6" x="-0.000086" y="0.000251" z="-0.000246" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000326" y="0.000268" z="-0.000246" status="filled"/>
      <marker id="9" x="-0.000203" y="0.000394" z="0.065802" status="filled"/>
      <marker id="10" x="0.000282" y="-0.000528" z="0.001648" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="0.000237" y="0.000632" z="0.001648" status="filled"/>
      <marker id="13" x="-0.000856" y="-0.000240" z="0.004159" status="seen"/>
      <marker id="14" x="0.000087" y="-0.000814" z="-0.000794" status="seen"/>
      <marker id="15" x="-0.000313" y="-0.000464" z="0.000461" status="seen"/>
      <marker id="16" x="0.000201" y="0.000280" z="0.000308" status="seen"/>
      <marker id="17" x="-0.000122" y="-0.000364" z="0.000000" status="seen"/>
    </frame>
    <frame id="15">
      <marker id="1" x="0.000300" y="-0.001059" z="-0.000270" status="seen"/>
      <marker id="2" x="0.000416" y="0.000479" z="-0.000476" status="seen"/>
      <marker id="3" x="0.000387" y="-0.000336" z="0.000188" status="seen"/>
      <marker id="4" x="-0.000067" y="-0.000128" z="0.001196" status="filled"/>
      <marker id="5" x="-0.000014" y="0.000641" z="0.037885" status="filled"/>
      <marker id="6" x="0.000051" y="-0.000435" z="0.001196" status="filled"/>
      <marker id="7" status="missing"/>
      <marker id="8" x="0.000233" y="0.000967" z="0.001196" status="filled"/>
      <marker id="9" x="0.000173" y="0.000773" z="0.065847" status="filled"/>
      <marker id="10" x="0.000275" y="-0.000528" z="0.001750" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.000004" y="0.000974" z="0.001750" status="filled"/>
      <marker id="13" x="-0.000523" y="0.000222" z="0.003573" status="seen"/>
      <marker id="14" x="0.000361" y="-0.000863" z="-0.001526" status="seen"/>
      <marker id="15" x="-0.000083" y="0.000691" z="0.000959" status="seen"/>
      <marker id="16" x="0.000097" y="-0.000521" z="0.000366" status="seen"/>
      <marker id="17" x="-0.000144" y="0.000284" z="0.000000" status="seen"/>
    </frame>
  </unit>
  <unit from="19" to="1" method="dtw-medoid" frames="5" instances="4" used="4" representative="w_antidisestablishmentarianism_2_1">
    <instance participant="P01" take="v01_back" k="1" source_start="16" source_end="20" file="results/P01/vtu/19-1/v01_back_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.108361"/>
    <instance participant="P01" take="w_antidisestablishmentarianism_1" k="1" source_start="52" source_end="55" file="results/P01/vtu/19-1/w_antidisestablishmentarianism_1_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.115388"/>
    <instance participant="P01" take="w_antidisestablishmentarianism_2" k="1" source_start="54" source_end="57" file="results/P01/vtu/19-1/w_antidisestablishmentarianism_2_1.xml" seen_fraction="0.941176" used="true" dtw_cost="0.107033"/>
    <instance participant="P01" take="w_map_1" k="1" source_start="16" source_end="20" file="results/P01/vtu/19-1/w_map_1_1.xml" seen_fraction="0.882353" used="true" dtw_cost="0.108501"/>
    <frame id="0">
      <marker id="1" x="0.043325" y="-0.022546" z="0.132331" status="seen"/>
      <marker id="2" x="0.023926" y="-0.021583" z="0.239160" status="filled"/>
      <marker id="3" x="0.025433" y="0.005971" z="0.189581" status="filled"/>
      <marker id="4" x="0.014339" y="-0.014152" z="0.239160" status="filled"/>
      <marker id="5" x="0.013474" y="0.010269" z="0.189581" status="filled"/>
      <marker id="6" x="0.006548" y="-0.006684" z="0.253538" status="filled"/>
      <marker id="7" x="0.007023" y="0.013159" z="0.092709" status="seen"/>
      <marker id="8" x="0.000185" y="-0.008089" z="0.253538" status="filled"/>
      <marker id="9" x="0.000622" y="0.014745" z="0.248021" status="seen"/>
      <marker id="10" x="-0.005216" y="-0.009010" z="0.288874" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.013632" y="-0.014035" z="0.288874" status="filled"/>
      <marker id="13" x="-0.015192" y="0.010357" z="0.240639" status="seen"/>
      <marker id="14" x="-0.023801" y="-0.023270" z="0.274584" status="seen"/>
      <marker id="15" x="-0.024475" y="0.005009" z="0.220540" status="seen"/>
      <marker id="16" x="-0.044166" y="-0.023628" z="0.148629" status="seen"/>
      <marker id="17" x="0.000237" y="-0.195010" z="-0.087555" status="seen"/>
    </frame>
    <frame id="1">
      <marker id="1" x="0.038611" y="-0.030262" z="0.112641" status="seen"/>
      <marker id="2" x="0.020457" y="-0.030559" z="0.219493" status="filled"/>
      <marker id="3" x="0.022056" y="-0.003890" z="0.167252" status="filled"/>
      <marker id="4" x="0.012354" y="-0.025597" z="0.219493" status="filled"/>
      <marker id="5" x="0.011432" y="0.000062" z="0.167252" status="filled"/>
      <marker id="6" x="0.005730" y="-0.019702" z="0.232679" status="filled"/>
      <marker id="7" x="0.006106" y="0.000302" z="0.067741" status="seen"/>
      <marker id="8" x="0.000400" y="-0.021348" z="0.232679" status="filled"/>
      <marker id="9" x="0.000548" y="0.001735" z="0.214749" status="seen"/>
      <marker id="10" x="-0.004798" y="-0.021483" z="0.265478" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.011459" y="-0.025706" z="0.265478" status="filled"/>
      <marker id="13" x="-0.012588" y="-0.001307" z="0.206248" status="seen"/>
      <marker id="14" x="-0.020283" y="-0.033211" z="0.250635" status="seen"/>
      <marker id="15" x="-0.021227" y="-0.003543" z="0.193620" status="seen"/>
      <marker id="16" x="-0.038633" y="-0.031811" z="0.124946" status="seen"/>
      <marker id="17" x="0.000296" y="-0.203145" z="-0.091365" status="seen"/>
    </frame>
    <frame id="2">
      <marker id="1" x="0.032405" y="-0.039561" z="0.085066" status="seen"/>
      <marker id="2" x="0.015932" y="-0.041674" z="0.192661" status="filled"/>
      <marker id="3" x="0.017551" y="-0.013735" z="0.135472" status="filled"/>
      <marker id="4" x="0.009564" y="-0.037345" z="0.192661" status="filled"/>
      <marker id="5" x="0.008919" y="-0.010769" z="0.135472" status="filled"/>
      <marker id="6" x="0.004504" y="-0.033169" z="0.205941" status="filled"/>
      <marker id="7" x="0.004791" y="-0.011686" z="0.034454" status="seen"/>
      <marker id="8" x="0.000333" y="-0.034041" z="0.205941" status="filled"/>
      <marker id="9" x="0.000516" y="-0.011171" z="0.177876" status="seen"/>
      <marker id="10" x="-0.003786" y="-0.034294" z="0.235332" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.008742" y="-0.037914" z="0.235331" status="filled"/>
      <marker id="13" x="-0.009631" y="-0.012077" z="0.167351" status="seen"/>
      <marker id="14" x="-0.016002" y="-0.043712" z="0.220365" status="seen"/>
      <marker id="15" x="-0.017285" y="-0.013147" z="0.157108" status="seen"/>
      <marker id="16" x="-0.032366" y="-0.041236" z="0.093954" status="seen"/>
      <marker id="17" x="0.000177" y="-0.227585" z="-0.102097" status="seen"/>
    </frame>
    <frame id="3">
      <marker id="1" x="0.025761" y="-0.055282" z="0.053739" status="seen"/>
      <marker id="2" x="0.011277" y="-0.040966" z="0.145952" status="filled"/>
      <marker id="3" x="0.012924" y="-0.047157" z="0.081238" status="filled"/>
      <marker id="4" x="0.006742" y="-0.035866" z="0.145952" status="filled"/>
      <marker id="5" x="0.006441" y="-0.047686" z="0.081238" status="filled"/>
      <marker id="6" x="0.003288" y="-0.031787" z="0.159127" status="filled"/>
      <marker id="7" x="0.003483" y="-0.050510" z="-0.020728" status="seen"/>
      <marker id="8" x="0.000176" y="-0.031502" z="0.159127" status="filled"/>
      <marker id="9" x="0.000355" y="-0.051057" z="0.122543" status="seen"/>
      <marker id="10" x="-0.002639" y="-0.032326" z="0.183028" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.006247" y="-0.036470" z="0.183027" status="filled"/>
      <marker id="13" x="-0.006990" y="-0.048272" z="0.105911" status="seen"/>
      <marker id="14" x="-0.011707" y="-0.041866" z="0.167535" status="seen"/>
      <marker id="15" x="-0.013103" y="-0.046898" z="0.094616" status="seen"/>
      <marker id="16" x="-0.025820" y="-0.056751" z="0.059513" status="seen"/>
      <marker id="17" x="0.000148" y="-0.262819" z="-0.117809" status="seen"/>
    </frame>
    <frame id="4">
      <marker id="1" x="0.019735" y="-0.082260" z="0.022795" status="seen"/>
      <marker id="2" x="0.007421" y="-0.014473" z="0.066652" status="filled"/>
      <marker id="3" x="0.009183" y="-0.127746" z="-0.008453" status="filled"/>
      <marker id="4" x="0.004661" y="-0.007635" z="0.066652" status="filled"/>
      <marker id="5" x="0.004505" y="-0.136147" z="-0.008453" status="filled"/>
      <marker id="6" x="0.002504" y="-0.000261" z="0.078039" status="filled"/>
      <marker id="7" x="0.002587" y="-0.143874" z="-0.111380" status="seen"/>
      <marker id="8" x="0.000120" y="0.000933" z="0.078039" status="filled"/>
      <marker id="9" x="-0.000105" y="-0.145004" z="0.033895" status="seen"/>
      <marker id="10" x="-0.001813" y="-0.000455" z="0.093157" status="filled"/>
      <marker id="11" status="missing"/>
      <marker id="12" x="-0.004740" y="-0.007182" z="0.093157" status="filled"/>
      <marker id="13" x="-0.005330" y="-0.136213" z="0.003889" status="seen"/>
      <marker id="14" x="-0.008146" y="-0.014768" z="0.075901" status="seen"/>
      <marker id="15" x="-0.009136" y="-0.127895" z="-0.010240" status="seen"/>
      <marker id="16" x="-0.019452" y="-0.083204" z="0.025481" status="seen"/>
      <marker id="17" x="0.000475" y="-0.303335" z="-0.136562" status="seen"/>
    </frame>
  </unit>
  <coverage units="8" missing="314">
    <missing from="0" to="2" reason="not recorded"/>
    <missing from="0" to="3" reason="not recorded"/>
    <missing from="0" to="4" reason="not recorded"/>
    <missing from="0" to="7" reason="not recorded"/>
    <missing from="0" to="8" reason="not recorded"/>
    <missing from="0" to="9" reason="not recorded"/>
    <missing from="0" to="10" reason="not recorded"/>
    <missing from="0" to="15" reason="not recorded"/>
    <missing from="0" to="16" reason="not recorded"/>
    <missing from="1" to="0" reason="not recorded"/>
    <missing from="1" to="2" reason="vowel-to-vowel"/>
    <missing from="1" to="3" reason="vowel-to-vowel"/>
    <missing from="1" to="4" reason="vowel-to-vowel"/>
    <missing from="1" to="5" reason="vowel-to-vowel"/>
    <missing from="1" to="6" reason="vowel-to-vowel"/>
    <missing from="1" to="7" reason="vowel-to-vowel"/>
    <missing from="1" to="8" reason="vowel-to-vowel"/>
    <missing from="1" to="9" reason="vowel-to-vowel"/>
    <missing from="1" to="10" reason="vowel-to-vowel"/>
    <missing from="1" to="12" reason="not recorded"/>
    <missing from="1" to="15" reason="not recorded"/>
    <missing from="2" to="0" reason="not recorded"/>
    <missing from="2" to="1" reason="vowel-to-vowel"/>
    <missing from="2" to="3" reason="vowel-to-vowel"/>
    <missing from="2" to="4" reason="vowel-to-vowel"/>
    <missing from="2" to="5" reason="vowel-to-vowel"/>
    <missing from="2" to="6" reason="vowel-to-vowel"/>
    <missing from="2" to="7" reason="vowel-to-vowel"/>
    <missing from="2" to="8" reason="vowel-to-vowel"/>
    <missing from="2" to="9" reason="vowel-to-vowel"/>
    <missing from="2" to="10" reason="vowel-to-vowel"/>
    <missing from="2" to="11" reason="not recorded"/>
    <missing from="2" to="13" reason="not recorded"/>
    <missing from="2" to="16" reason="not recorded"/>
    <missing from="2" to="18" reason="not recorded"/>
    <missing from="2" to="19" reason="not recorded"/>
    <missing from="3" to="0" reason="not recorded"/>
    <missing from="3" to="1" reason="vowel-to-vowel"/>
    <missing from="3" to="2" reason="vowel-to-vowel"/>
    <missing from="3" to="4" reason="vowel-to-vowel"/>
    <missing from="3" to="5" reason="vowel-to-vowel"/>
    <missing from="3" to="6" reason="vowel-to-vowel"/>
    <missing from="3" to="7" reason="vowel-to-vowel"/>
    <missing from="3" to="8" reason="vowel-to-vowel"/>
    <missing from="3" to="9" reason="vowel-to-vowel"/>
    <missing from="3" to="10" reason="vowel-to-vowel"/>
    <missing from="3" to="12" reason="not recorded"/>
    <missing from="3" to="13" reason="not recorded"/>
    <missing from="3" to="14" reason="not recorded"/>
    <missing from="3" to="15" reason="not recorded"/>
    <missing from="3" to="16" reason="not recorded"/>
    <missing from="3" to="17" reason="not recorded"/>
    <missing from="3" to="18" reason="not recorded"/>
    <missing from="3" to="19" reason="not recorded"/>
    <missing from="4" to="0" reason="not recorded"/>
    <missing from="4" to="1" reason="vowel-to-vowel"/>
    <missing from="4" to="2" reason="vowel-to-vowel"/>
    <missing from="4" to="3" reason="vowel-to-vowel"/>
    <missing from="4" to="5" reason="vowel-to-vowel"/>
    <missing from="4" to="6" reason="vowel-to-vowel"/>
    <missing from="4" to="7" reason="vowel-to-vowel"/>
    <missing from="4" to="8" reason="vowel-to-vowel"/>
    <missing from="4" to="9" reason="vowel-to-vowel"/>
    <missing from="4" to="10" reason="vowel-to-vowel"/>
    <missing from="4" to="11" reason="not in script"/>
    <missing from="4" to="12" reason="not recorded"/>
    <missing from="4" to="13" reason="not recorded"/>
    <missing from="4" to="14" reason="not recorded"/>
    <missing from="4" to="15" reason="not recorded"/>
    <missing from="4" to="16" reason="not recorded"/>
    <missing from="4" to="17" reason="not recorded"/>
    <missing from="4" to="18" reason="not recorded"/>
    <missing from="4" to="19" reason="not recorded"/>
    <missing from="5" to="2" reason="vowel-to-vowel"/>
    <missing from="5" to="3" reason="vowel-to-vowel"/>
    <missing from="5" to="4" reason="vowel-to-vowel"/>
    <missing from="5" to="6" reason="vowel-to-vowel"/>
    <missing from="5" to="7" reason="vowel-to-vowel"/>
    <missing from="5" to="8" reason="vowel-to-vowel"/>
    <missing from="5" to="9" reason="vowel-to-vowel"/>
    <missing from="5" to="10" reason="vowel-to-vowel"/>
    <missing from="5" to="12" reason="not recorded"/>
    <missing from="5" to="15" reason="not recorded"/>
    <missing from="5" to="16" reason="not recorded"/>
    <missing from="5" to="18" reason="not recorded"/>
    <missing from="5" to="19" reason="not recorded"/>
    <missing from="6" to="1" reason="vowel-to-vowel"/>
    <missing from="6" to="3" reason="vowel-to-vowel"/>
    <missing from="6" to="4" reason="vowel-to-vowel"/>
    <missing from="6" to="5" reason="vowel-to-vowel"/>
    <missing from="6" to="7" reason="vowel-to-vowel"/>
    <missing from="6" to="8" reason="vowel-to-vowel"/>
    <missing from="6" to="9" reason="vowel-to-vowel"/>
    <missing from="6" to="10" reason="vowel-to-vowel"/>
    <missing from="6" to="11" reason="not recorded"/>
    <missing from="6" to="12" reason="not recorded"/>
    <missing from="6" to="13" reason="not recorded"/>
    <missing from="6" to="14" reason="not recorded"/>
    <missing from="6" to="15" reason="not recorded"/>
    <missing from="6" to="16" reason="not recorded"/>
    <missing from="6" to="17" reason="not recorded"/>
    <missing from="6" to="18" reason="not recorded"/>
    <missing from="6" to="19" reason="not recorded"/>
    <missing from="7" to="0" reason="not recorded"/>
    <missing from="7" to="1" reason="vowel-to-vowel"/>
    <missing from="7" to="2" reason="vowel-to-vowel"/>
    <missing from="7" to="3" reason="vowel-to-vowel"/>
    <missing from="7" to="4" reason="vowel-to-vowel"/>
    <missing from="7" to="5" reason="vowel-to-vowel"/>
    <missing from="7" to="6" reason="vowel-to-vowel"/>
    <missing from="7" to="8" reason="vowel-to-vowel"/>
    <missing from="7" to="9" reason="vowel-to-vowel"/>
    <missing from="7" to="10" reason="vowel-to-vowel"/>
    <missing from="7" to="11" reason="not recorded"/>
    <missing from="7" to="12" reason="not recorded"/>
    <missing from="7" to="13" reason="not recorded"/>
    <missing from="7" to="14" reason="not recorded"/>
    <missing from="7" to="15" reason="not recorded"/>
    <missing from="7" to="16" reason="not recorded"/>
    <missing from="7" to="17" reason="not recorded"/>
    <missing from="7" to="18" reason="not recorded"/>
    <missing from="7" to="19" reason="not recorded"/>
    <missing from="8" to="0" reason="not recorded"/>
    <missing from="8" to="1" reason="vowel-to-vowel"/>
    <missing from="8" to="2" reason="vowel-to-vowel"/>
    <missing from="8" to="3" reason="vowel-to-vowel"/>
    <missing from="8" to="4" reason="vowel-to-vowel"/>
    <missing from="8" to="5" reason="vowel-to-vowel"/>
    <missing from="8" to="6" reason="vowel-to-vowel"/>
    <missing from="8" to="7" reason="vowel-to-vowel"/>
    <missing from="8" to="9" reason="vowel-to-vowel"/>
    <missing from="8" to="10" reason="vowel-to-vowel"/>
    <missing from="8" to="11" reason="not recorded"/>
    <missing from="8" to="12" reason="not recorded"/>
    <missing from="8" to="13" reason="not recorded"/>
    <missing from="8" to="14" reason="not recorded"/>
    <missing from="8" to="15" reason="not recorded"/>
    <missing from="8" to="16" reason="not recorded"/>
    <missing from="8" to="17" reason="not recorded"/>
    <missing from="8" to="18" reason="not recorded"/>
    <missing from="8" to="19" reason="not recorded"/>
    <missing from="9" to="0" reason="not recorded"/>
    <missing from="9" to="1" reason="vowel-to-vowel"/>
    <missing from="9" to="2" reason="vowel-to-vowel"/>
    <missing from="9" to="3" reason="vowel-to-vowel"/>
    <missing from="9" to="4" reason="vowel-to-vowel"/>
    <missing from="9" to="5" reason="vowel-to-vowel"/>
    <missing from="9" to="6" reason="vowel-to-vowel"/>
    <missing from="9" to="7" reason="vowel-to-vowel"/>
    <missing from="9" to="8" reason="vowel-to-vowel"/>
    <missing from="9" to="10" reason="vowel-to-vowel"/>
    <missing from="9" to="11" reason="not in script"/>
    <missing from="9" to="12" reason="not recorded"/>
    <missing from="9" to="13" reason="not in script"/>
    <missing from="9" to="14" reason="not in script"/>
    <missing from="9" to="15" reason="not recorded"/>
    <missing from="9" to="16" reason="not in script"/>
    <missing from="9" to="17" reason="not in script"/>
    <missing from="9" to="18" reason="not in script"/>
    <missing from="9" to="19" reason="not in script"/>
    <missing from="10" to="0" reason="not recorded"/>
    <missing from="10" to="1" reason="vowel-to-vowel"/>
    <missing from="10" to="2" reason="vowel-to-vowel"/>
    <missing from="10" to="3" reason="vowel-to-vowel"/>
    <missing from="10" to="4" reason="vowel-to-vowel"/>
    <missing from="10" to="5" reason="vowel-to-vowel"/>
    <missing from="10" to="6" reason="vowel-to-vowel"/>
    <missing from="10" to="7" reason="vowel-to-vowel"/>
    <missing from="10" to="8" reason="vowel-to-vowel"/>
    <missing from="10" to="9" reason="vowel-to-vowel"/>
    <missing from="10" to="12" reason="not recorded"/>
    <missing from="10" to="14" reason="not recorded"/>
    <missing from="10" to="15" reason="not recorded"/>
    <missing from="10" to="16" reason="not recorded"/>
    <missing from="10" to="18" reason="not recorded"/>
    <missing from="10" to="19" reason="not recorded"/>
    <missing from="11" to="2" reason="not recorded"/>
    <missing from="11" to="3" reason="not recorded"/>
    <missing from="11" to="4" reason="not recorded"/>
    <missing from="11" to="6" reason="not recorded"/>
    <missing from="11" to="7" reason="not recorded"/>
    <missing from="11" to="8" reason="not recorded"/>
    <missing from="11" to="9" reason="not recorded"/>
    <missing from="11" to="12" reason="not recorded"/>
    <missing from="11" to="13" reason="not recorded"/>
    <missing from="11" to="14" reason="not recorded"/>
    <missing from="11" to="15" reason="not recorded"/>
    <missing from="11" to="16" reason="not recorded"/>
    <missing from="11" to="17" reason="not recorded"/>
    <missing from="11" to="18" reason="not recorded"/>
    <missing from="11" to="19" reason="not recorded"/>
    <missing from="12" to="0" reason="not recorded"/>
    <missing from="12" to="1" reason="not recorded"/>
    <missing from="12" to="3" reason="not recorded"/>
    <missing from="12" to="4" reason="not recorded"/>
    <missing from="12" to="6" reason="not recorded"/>
    <missing from="12" to="7" reason="not recorded"/>
    <missing from="12" to="8" reason="not recorded"/>
    <missing from="12" to="9" reason="not recorded"/>
    <missing from="12" to="10" reason="not recorded"/>
    <missing from="12" to="11" reason="not recorded"/>
    <missing from="12" to="13" reason="not recorded"/>
    <missing from="12" to="14" reason="not recorded"/>
    <missing from="12" to="15" reason="not recorded"/>
    <missing from="12" to="16" reason="not recorded"/>
    <missing from="12" to="17" reason="not recorded"/>
    <missing from="12" to="18" reason="not recorded"/>
    <missing from="13" to="3" reason="not recorded"/>
    <missing from="13" to="4" reason="not recorded"/>
    <missing from="13" to="6" reason="not recorded"/>
    <missing from="13" to="7" reason="not recorded"/>
    <missing from="13" to="8" reason="not recorded"/>
    <missing from="13" to="9" reason="not recorded"/>
    <missing from="13" to="11" reason="not recorded"/>
    <missing from="13" to="12" reason="not recorded"/>
    <missing from="13" to="14" reason="not recorded"/>
    <missing from="13" to="15" reason="not recorded"/>
    <missing from="13" to="16" reason="not recorded"/>
    <missing from="13" to="18" reason="not recorded"/>
    <missing from="13" to="19" reason="not recorded"/>
    <missing from="14" to="2" reason="not recorded"/>
    <missing from="14" to="3" reason="not recorded"/>
    <missing from="14" to="4" reason="not recorded"/>
    <missing from="14" to="6" reason="not recorded"/>
    <missing from="14" to="7" reason="not recorded"/>
    <missing from="14" to="8" reason="not recorded"/>
    <missing from="14" to="9" reason="not recorded"/>
    <missing from="14" to="10" reason="not recorded"/>
    <missing from="14" to="11" reason="not recorded"/>
    <missing from="14" to="12" reason="not recorded"/>
    <missing from="14" to="13" reason="not recorded"/>
    <missing from="14" to="15" reason="not recorded"/>
    <missing from="14" to="16" reason="not recorded"/>
    <missing from="14" to="17" reason="not recorded"/>
    <missing from="14" to="18" reason="not recorded"/>
    <missing from="15" to="1" reason="not recorded"/>
    <missing from="15" to="2" reason="not recorded"/>
    <missing from="15" to="3" reason="not recorded"/>
    <missing from="15" to="4" reason="not recorded"/>
    <missing from="15" to="5" reason="not recorded"/>
    <missing from="15" to="6" reason="not recorded"/>
    <missing from="15" to="7" reason="not recorded"/>
    <missing from="15" to="8" reason="not recorded"/>
    <missing from="15" to="9" reason="not recorded"/>
    <missing from="15" to="10" reason="not recorded"/>
    <missing from="15" to="11" reason="not recorded"/>
    <missing from="15" to="12" reason="not recorded"/>
    <missing from="15" to="13" reason="not recorded"/>
    <missing from="15" to="14" reason="not recorded"/>
    <missing from="15" to="16" reason="not recorded"/>
    <missing from="15" to="17" reason="not recorded"/>
    <missing from="15" to="18" reason="not recorded"/>
    <missing from="15" to="19" reason="not recorded"/>
    <missing from="16" to="1" reason="not recorded"/>
    <missing from="16" to="2" reason="not recorded"/>
    <missing from="16" to="3" reason="not recorded"/>
    <missing from="16" to="4" reason="not recorded"/>
    <missing from="16" to="5" reason="not recorded"/>
    <missing from="16" to="6" reason="not recorded"/>
    <missing from="16" to="7" reason="not recorded"/>
    <missing from="16" to="8" reason="not recorded"/>
    <missing from="16" to="9" reason="not recorded"/>
    <missing from="16" to="10" reason="not recorded"/>
    <missing from="16" to="11" reason="not recorded"/>
    <missing from="16" to="12" reason="not recorded"/>
    <missing from="16" to="13" reason="not recorded"/>
    <missing from="16" to="14" reason="not recorded"/>
    <missing from="16" to="15" reason="not recorded"/>
    <missing from="16" to="17" reason="not recorded"/>
    <missing from="16" to="18" reason="not recorded"/>
    <missing from="16" to="19" reason="not recorded"/>
    <missing from="17" to="4" reason="not recorded"/>
    <missing from="17" to="6" reason="not recorded"/>
    <missing from="17" to="7" reason="not recorded"/>
    <missing from="17" to="8" reason="not recorded"/>
    <missing from="17" to="9" reason="not recorded"/>
    <missing from="17" to="11" reason="not recorded"/>
    <missing from="17" to="12" reason="not recorded"/>
    <missing from="17" to="14" reason="not recorded"/>
    <missing from="17" to="15" reason="not recorded"/>
    <missing from="17" to="16" reason="not recorded"/>
    <missing from="17" to="18" reason="not recorded"/>
    <missing from="17" to="19" reason="not recorded"/>
    <missing from="18" to="2" reason="not recorded"/>
    <missing from="18" to="3" reason="not recorded"/>
    <missing from="18" to="4" reason="not recorded"/>
    <missing from="18" to="5" reason="not recorded"/>
    <missing from="18" to="6" reason="not recorded"/>
    <missing from="18" to="7" reason="not recorded"/>
    <missing from="18" to="8" reason="not recorded"/>
    <missing from="18" to="9" reason="not recorded"/>
    <missing from="18" to="10" reason="not recorded"/>
    <missing from="18" to="11" reason="not recorded"/>
    <missing from="18" to="12" reason="not recorded"/>
    <missing from="18" to="13" reason="not recorded"/>
    <missing from="18" to="14" reason="not recorded"/>
    <missing from="18" to="15" reason="not recorded"/>
    <missing from="18" to="16" reason="not recorded"/>
    <missing from="18" to="17" reason="not recorded"/>
    <missing from="18" to="19" reason="not in script"/>
    <missing from="19" to="2" reason="not recorded"/>
    <missing from="19" to="3" reason="not recorded"/>
    <missing from="19" to="4" reason="not recorded"/>
    <missing from="19" to="5" reason="not recorded"/>
    <missing from="19" to="7" reason="not recorded"/>
    <missing from="19" to="8" reason="not recorded"/>
    <missing from="19" to="9" reason="not recorded"/>
    <missing from="19" to="10" reason="not recorded"/>
    <missing from="19" to="11" reason="not recorded"/>
    <missing from="19" to="13" reason="not recorded"/>
    <missing from="19" to="15" reason="not recorded"/>
    <missing from="19" to="16" reason="not recorded"/>
    <missing from="19" to="17" reason="not recorded"/>
    <missing from="19" to="18" reason="not recorded"/>
  </coverage>
</bank>
