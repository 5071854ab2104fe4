<?xml version="1.0" encoding="UTF-8"?>
<!-- enc2sumo: every waterway link as a pair of opposite edges; shapes in longitude,latitude -->
<edges>
    <edge id="e0" from="n0" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.347815644,38.407065600 -76.362229262,38.443622922">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1560.7"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e0" from="n1" to="n0" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.362502829,38.443556171 -76.348089088,38.406998884">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1560.7"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e1" from="n2" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.411507677,38.434426184 -76.446732186,38.477655555 -76.446960599,38.477911159 -76.447217657,38.478152486 -76.447499768,38.478375851 -76.447804911,38.478579652 -76.448130896,38.478762427 -76.448475386,38.478922866 -76.448835911,38.479059817 -76.449209885,38.479172299 -76.449594625,38.479259505 -76.449987373,38.479320809 -76.450385312,38.479355772 -76.450782550,38.479364079 -76.456474050,38.479293437">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="729.2"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e1" from="n3" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.456469517,38.479068206 -76.450784103,38.479138772 -76.450405074,38.479130846 -76.450031275,38.479098004 -76.449662352,38.479040418 -76.449300950,38.478958502 -76.448949662,38.478852844 -76.448611007,38.478724200 -76.448287414,38.478573494 -76.447981202,38.478401806 -76.447694570,38.478210368 -76.447429571,38.478000553 -76.447188106,38.477773865 -76.446970161,38.477529976 -76.411748848,38.434304696">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="729.2"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e2" from="n2" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.411595062,38.434255878 -76.362332914,38.443479969">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="940.0"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e2" from="n1" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.362399177,38.443699124 -76.411661464,38.434475003">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="940.0"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e3" from="n1" to="n4" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.362228636,38.443621293 -76.376698394,38.482336077">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="949.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e3" from="n4" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.376973344,38.482272547 -76.362503454,38.443557800">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="949.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e4" from="n3" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.456375738,38.479097243 -76.413007102,38.509871307">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="729.2"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e4" from="n5" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.413199180,38.510038534 -76.456567830,38.479264400">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="729.2"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e5" from="n4" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.376736073,38.482385137 -76.413003349,38.510035776">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="949.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e5" from="n5" to="n4" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.413202933,38.509874065 -76.376935665,38.482223487">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="949.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e6" from="n5" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.412975929,38.510006832 -76.421325201,38.522636008 -76.421461607,38.522861502 -76.421577323,38.523094025 -76.424345455,38.529296020">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1399.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e6" from="n6" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.424616067,38.529221485 -76.421846233,38.523015726 -76.421724959,38.522772036 -76.421582002,38.522535713 -76.413230353,38.509903009">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1399.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e7" from="n7" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="18.70" spreadType="right" shape="-76.267525970,38.518143683 -76.286068631,38.520018852 -76.286429172,38.520066929 -76.286782586,38.520137401 -76.287127650,38.520229952 -76.287463123,38.520344324 -76.291354106,38.521819524 -76.291681886,38.521931740 -76.292020695,38.522024008 -76.292367560,38.522095453 -76.292720412,38.522145647 -76.293077143,38.522174291 -76.293434588,38.522181194 -76.298699111,38.522122917 -76.299056083,38.522129971 -76.299410201,38.522158919 -76.299760337,38.522209604 -76.300104333,38.522281713 -76.300440067,38.522374802 -76.300765470,38.522488296 -76.301078536,38.522621496 -76.301377335,38.522773582 -76.301660025,38.522943614 -76.301925648,38.523131100 -76.307940612,38.527724000 -76.308118049,38.527870546 -76.308279638,38.528026933 -76.308425110,38.528192797 -76.308553567,38.528367114 -76.308664219,38.528548812 -76.308756381,38.528736769 -76.308829486,38.528929826 -76.308883084,38.529126794 -76.308916843,38.529326458 -76.308930555,38.529527587 -76.308924135,38.529728941 -76.308897624,38.529929279 -76.308851184,38.530127365 -76.308785101,38.530321978 -76.308699782,38.530511919 -76.308595755,38.530696016 -76.308473659,38.530873134 -76.308334247,38.531042182 -76.308178379,38.531202116 -76.308006312,38.531352566 -76.304868267,38.533888483 -76.304625359,38.534100851 -76.304403772,38.534328191 -76.304205575,38.534568485 -76.304031991,38.534820253 -76.303884089,38.535081941 -76.303762783,38.535351937 -76.303668820,38.535628577 -76.303602780,38.535910154 -76.303565071,38.536194933 -76.303555950,38.536480330 -76.303587310,38.538217634 -76.303609136,38.538522477 -76.303663609,38.538825684 -76.303750280,38.539124232 -76.303868539,38.539416016 -76.304017553,38.539698977 -76.304196269,38.539971122 -76.304402831,38.540229779 -76.308157360,38.544519513 -76.308374888,38.544748244 -76.308615293,38.544963488 -76.308876462,38.545163255 -76.309156784,38.545346313 -76.309454533,38.545511533 -76.309767871,38.545657897 -76.310094867,38.545784501 -76.310433504,38.545890566 -76.310781695,38.545975438 -76.311136264,38.546038409 -76.323058206,38.547771814">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="74.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e7" from="n8" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="18.70" spreadType="right" shape="-76.323077728,38.547688976 -76.311157871,38.545955874 -76.310809468,38.545893997 -76.310469329,38.545811088 -76.310138521,38.545707476 -76.309819087,38.545583799 -76.309512993,38.545440819 -76.309222130,38.545279419 -76.308948288,38.545100594 -76.308693158,38.544905446 -76.308458312,38.544695179 -76.308244566,38.544470425 -76.304492504,38.540183516 -76.304289535,38.539929357 -76.304114950,38.539663506 -76.303969383,38.539387088 -76.303853858,38.539102052 -76.303769191,38.538810408 -76.303715977,38.538514212 -76.303694529,38.538214671 -76.303663230,38.536480790 -76.303672191,38.536200356 -76.303709028,38.535922161 -76.303773541,38.535647095 -76.303865331,38.535376851 -76.303983832,38.535113098 -76.304128313,38.534857460 -76.304297884,38.534611514 -76.304491498,38.534376775 -76.304707962,38.534154692 -76.304946645,38.533946017 -76.308084690,38.531410098 -76.308260981,38.531255954 -76.308421971,38.531090763 -76.308565965,38.530916159 -76.308692074,38.530733220 -76.308799520,38.530543072 -76.308887643,38.530346888 -76.308955897,38.530145878 -76.309003864,38.529941281 -76.309031246,38.529734359 -76.309037876,38.529526387 -76.309023713,38.529318647 -76.308988844,38.529112421 -76.308933485,38.528908979 -76.308857977,38.528709577 -76.308762785,38.528515442 -76.308648497,38.528327773 -76.308515817,38.528147726 -76.308365564,38.527976411 -76.308198663,38.527814884 -76.308016871,38.527664741 -76.301998887,38.523069538 -76.301728564,38.522878735 -76.301439183,38.522704678 -76.301133312,38.522548993 -76.300812836,38.522412640 -76.300479731,38.522296460 -76.300136051,38.522201168 -76.299783914,38.522127352 -76.299425491,38.522075468 -76.299062991,38.522045834 -76.298699703,38.522038655 -76.293435152,38.522096933 -76.293083923,38.522090150 -76.292735440,38.522062168 -76.292390747,38.522013135 -76.292051902,38.521943342 -76.291720927,38.521853208 -76.291398847,38.521742943 -76.287507791,38.520267715 -76.287166381,38.520151320 -76.286813150,38.520056577 -76.286451372,38.519984438 -76.286084449,38.519935510 -76.267539671,38.518060127">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="74.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e8" from="n9" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.484818134,38.526269210 -76.482113268,38.528463658">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="665.3"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e8" from="n10" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.482319278,38.528620351 -76.485024144,38.526425898">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="665.3"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e9" from="n10" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.482213962,38.528429391 -76.424478540,38.529146136">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1266.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e9" from="n6" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.424482982,38.529371369 -76.482218583,38.528654618">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1266.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e10" from="n10" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.482079082,38.528509272 -76.458557317,38.589289381">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1266.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e10" from="n11" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.458831911,38.589354897 -76.482353463,38.528574737">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1266.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e11" from="n6" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.424337395,38.529260497 -76.424422571,38.533579829">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1267.9"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e11" from="n12" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.424709320,38.533576340 -76.424624127,38.529257008">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1267.9"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e12" from="n12" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.424484568,38.533485350 -76.392994454,38.550526119 -76.392671874,38.550717166 -76.392369096,38.550930896 -76.392090825,38.551164267 -76.391839120,38.551415552 -76.391615843,38.551682893 -76.391422647,38.551964312 -76.391262188,38.552255502 -76.386477386,38.562075971">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="842.5"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e12" from="n13" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.386745342,38.562156466 -76.391527907,38.552340512 -76.391681011,38.552062670 -76.391862487,38.551798321 -76.392072219,38.551547197 -76.392308656,38.551311154 -76.392570047,38.551091939 -76.392854458,38.550891174 -76.393162252,38.550708883 -76.424647323,38.533670819">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="842.5"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e13" from="n12" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.424466135,38.533658950 -76.426580006,38.535268614 -76.426830035,38.535475062 -76.427056160,38.535694943 -76.427258899,38.535928469 -76.427436926,38.536174111 -76.427590302,38.536432327 -76.432939323,38.546478804">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="822.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e13" from="n14" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.433203948,38.546391895 -76.427852657,38.536341223 -76.427691914,38.536070605 -76.427502391,38.535809102 -76.427286560,38.535560497 -76.427045834,38.535326419 -76.426783796,38.535110055 -76.424665756,38.533497220">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="822.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e14" from="n14" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.432928830,38.546445737 -76.436178886,38.573990437 -76.436196737,38.574231222 -76.436193565,38.574470470 -76.436169527,38.574708986 -76.436124374,38.574947560 -76.433702924,38.585288598">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="568.7"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e14" from="n15" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.433985183,38.585329321 -76.436407482,38.574984482 -76.436454802,38.574734450 -76.436480391,38.574480537 -76.436483768,38.574225844 -76.436465059,38.573973495 -76.433214441,38.546424962">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="568.7"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e15" from="n8" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.323070031,38.547843016 -76.324214484,38.547830074 -76.324509826,38.547835843 -76.324800878,38.547859561 -76.325088663,38.547901139 -76.325371407,38.547960320 -76.325647368,38.548036738 -76.325914843,38.548129924 -76.326172185,38.548239303 -76.326417806,38.548364200 -76.326650193,38.548503845 -76.326870010,38.548658856 -76.339669455,38.558422198">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1299.0"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e15" from="n16" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.339869337,38.558260608 -76.327065854,38.548494205 -76.326833461,38.548330325 -76.326583173,38.548179923 -76.326318632,38.548045406 -76.326041467,38.547927602 -76.325753388,38.547827238 -76.325456171,38.547744933 -76.325151647,38.547681194 -76.324841695,38.547636413 -76.324528224,38.547610868 -76.324215985,38.547604770 -76.323065903,38.547617774">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1299.0"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e16" from="n16" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.339707123,38.558442867 -76.349816447,38.562267526 -76.350149273,38.562381203 -76.350494905,38.562475079 -76.350848736,38.562547724 -76.351208654,38.562598705 -76.351572511,38.562627717 -76.351935362,38.562634535 -76.386613528,38.562228836">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1241.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e16" from="n13" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.386609200,38.562003601 -76.351936684,38.562409233 -76.351590463,38.562402727 -76.351248675,38.562375475 -76.350910587,38.562327586 -76.350578217,38.562259347 -76.350253549,38.562171165 -76.349935977,38.562062698 -76.339831669,38.558239938">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1241.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e17" from="n16" to="n72" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.339625956,38.558340583 -76.339064898,38.618900552">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1778.2"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e17" from="n72" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.339352019,38.618902189 -76.339912836,38.558342222">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1778.2"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e18" from="n13" to="n18" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.386467930,38.562117917 -76.386522208,38.564942361 -76.386513697,38.565218641 -76.386477892,38.565491343 -76.386414944,38.565760998 -76.386325243,38.566025945 -76.386209340,38.566284550 -76.386067951,38.566535218 -76.385901946,38.566776403 -76.385712349,38.567006619 -76.385500328,38.567224446 -76.385265309,38.567430189 -76.384273552,38.568232636 -76.384017904,38.568457133 -76.383784662,38.568699087 -76.383578907,38.568953229 -76.375814125,38.579467129">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="882.6"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e18" from="n18" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.376062383,38.579580118 -76.383824202,38.569070181 -76.384020526,38.568827687 -76.384239621,38.568600408 -76.384483551,38.568386201 -76.385475151,38.567583878 -76.385721459,38.567368252 -76.385947169,38.567136360 -76.386149007,38.566891279 -76.386325730,38.566634521 -76.386476248,38.566367668 -76.386599634,38.566092366 -76.386695126,38.565810312 -76.386762136,38.565523245 -76.386800252,38.565232935 -76.386809171,38.564943385 -76.386754797,38.562114519">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="882.6"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e19" from="n18" to="n72" priority="1" numLanes="1" speed="8.00" allow="ship" width="12.85" spreadType="right" shape="-76.375907258,38.579507925 -76.370527743,38.586051583 -76.365297941,38.592411777 -76.365141769,38.592589672 -76.364972218,38.592759856 -76.349035034,38.607794788 -76.348800265,38.607999671 -76.347170957,38.609316198 -76.346983555,38.609456178 -76.346783296,38.609583831 -76.346570890,38.609698761 -76.346347645,38.609800261 -76.346114938,38.609887704 -76.345874204,38.609960552 -76.345626927,38.610018354 -76.345374633,38.610060755 -76.345118876,38.610087494 -76.344859725,38.610098468 -76.344685585,38.610106287 -76.344511425,38.610125847 -76.344340010,38.610156941 -76.344172580,38.610199343 -76.344010344,38.610252748 -76.343854473,38.610316769 -76.343706094,38.610390945 -76.343566278,38.610474738 -76.343436036,38.610567545 -76.343316308,38.610668694 -76.343207960,38.610777455 -76.343111774,38.610893042 -76.343028444,38.611014620 -76.342958886,38.611140746 -76.339173993,38.618891010">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="51.4"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e19" from="n72" to="n18" priority="1" numLanes="1" speed="8.00" allow="ship" width="12.85" spreadType="right" shape="-76.339242923,38.618911731 -76.343027248,38.611162614 -76.343094936,38.611039879 -76.343175292,38.610922640 -76.343268045,38.610811178 -76.343372527,38.610706299 -76.343487981,38.610608759 -76.343613575,38.610519265 -76.343748401,38.610438462 -76.343891485,38.610366934 -76.344041793,38.610305197 -76.344198239,38.610253699 -76.344359694,38.610212809 -76.344524991,38.610182825 -76.344692936,38.610163963 -76.344863823,38.610156291 -76.345125749,38.610145198 -76.345387255,38.610117859 -76.345645222,38.610074505 -76.345898057,38.610015403 -76.346144202,38.609940918 -76.346382140,38.609851509 -76.346610403,38.609747728 -76.346827585,38.609630213 -76.347032345,38.609499691 -76.347222896,38.609357358 -76.348854201,38.608039217 -76.349090865,38.607832681 -76.365029662,38.592796215 -76.365201270,38.592623967 -76.365359336,38.592443914 -76.370589738,38.586082983 -76.375969249,38.579539323">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="51.4"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e20" from="n15" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.433815116,38.585419274 -76.458665713,38.589432459">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="3542.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e20" from="n11" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.458723515,38.589211819 -76.433872992,38.585198645">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="3542.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e21" from="n15" to="n19" priority="1" numLanes="1" speed="8.00" allow="ship" width="34.69" spreadType="right" shape="-76.433749132,38.585285410 -76.431156022,38.591724144 -76.431099425,38.591876071 -76.420714267,38.622170356">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="138.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e21" from="n19" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="34.69" spreadType="right" shape="-76.420906631,38.622210957 -76.431291151,38.591918296 -76.431346534,38.591769628 -76.433938976,38.585332508">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="138.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e22" from="n20" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.475201862,38.589002554 -76.458692335,38.589209526">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="705.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e22" from="n11" to="n20" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.458696893,38.589434752 -76.475206471,38.589227779">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="705.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e23" from="n20" to="n73" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.475062412,38.589097654 -76.465834732,38.635079452">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="705.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e23" from="n73" to="n20" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.466118419,38.635114497 -76.475345921,38.589132680">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="705.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e24" from="n11" to="n73" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.458552217,38.589336083 -76.465834090,38.635110929">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2814.6"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e24" from="n73" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.466119061,38.635083020 -76.458837011,38.589308195">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2814.6"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e25" from="n22" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.098264877,38.597693101 -76.100269021,38.597674274 -76.100629562,38.597682265 -76.100985247,38.597712718 -76.101336665,38.597765499 -76.101684327,38.597840872 -76.116517099,38.601565249 -76.116842827,38.601658039 -76.117155928,38.601769385 -76.117457141,38.601899364 -76.117744671,38.602047202 -76.118016799,38.602212016 -76.118273962,38.602394283 -76.131020901,38.612154186 -76.131272379,38.612363081 -76.131499470,38.612585576 -76.131704316,38.612823771 -76.139392159,38.622599979 -76.139582579,38.622823436 -76.139794847,38.623037042 -76.140026380,38.623237955 -76.140275948,38.623425108 -76.140540208,38.623596199 -76.178090089,38.646141398 -76.178388028,38.646306222 -76.178703747,38.646453570 -76.179033071,38.646581296 -76.179374023,38.646688634 -76.179721894,38.646774283 -76.197052297,38.650467544 -76.197413741,38.650557558 -76.197761398,38.650670266 -76.198095683,38.650805584 -76.198414209,38.650962548 -76.198714703,38.651140035 -76.198997283,38.651338369 -76.200932307,38.652816553">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="262.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e25" from="n23" to="n22" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.201132763,38.652655193 -76.199193391,38.651173691 -76.198897237,38.650965830 -76.198577339,38.650776882 -76.198238244,38.650609783 -76.197882374,38.650465726 -76.197512267,38.650345740 -76.197133461,38.650251403 -76.179802623,38.646558050 -76.179470695,38.646476326 -76.179150423,38.646375499 -76.178841073,38.646255519 -76.178544503,38.646117108 -76.178260219,38.645959839 -76.140718956,38.623419845 -76.140466807,38.623256594 -76.140232374,38.623080791 -76.140014882,38.622892063 -76.139815487,38.622691412 -76.139633793,38.622478195 -76.131945600,38.612701582 -76.131730915,38.612451946 -76.131489160,38.612215084 -76.131225602,38.611996157 -76.118470500,38.602230022 -76.118200985,38.602039002 -76.117911286,38.601863547 -76.117605193,38.601706164 -76.117284532,38.601567793 -76.116951217,38.601449259 -76.116609844,38.601352012 -76.101766331,38.597624938 -76.101401971,38.597545945 -76.101027863,38.597489756 -76.100649212,38.597457337 -76.100271355,38.597448962 -76.098261444,38.597467843">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="262.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e26" from="n17" to="n24" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.338037514,38.621006486 -76.338077651,38.623166198">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="810.4"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e26" from="n24" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.338364766,38.623162914 -76.338324621,38.621003202">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="810.4"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e27" from="n19" to="n25" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.420668027,38.622176456 -76.415797824,38.652225978 -76.415767507,38.652486542 -76.415760821,38.652748135 -76.415840856,38.656813286">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="682.2"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e27" from="n25" to="n19" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.416128096,38.656809808 -76.416048124,38.652748653 -76.416054503,38.652499047 -76.416083430,38.652250424 -76.420952871,38.622204856">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="682.2"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e28" from="n24" to="n74" priority="1" numLanes="1" speed="8.00" allow="ship" width="23.47" spreadType="right" shape="-76.338161364,38.623188891 -76.343486134,38.631246300 -76.343671269,38.631500808 -76.343882643,38.631743704 -76.344118216,38.631972492 -76.344375531,38.632184921 -76.383869504,38.662249041 -76.384140717,38.662474099 -76.384385087,38.662715861 -76.384601776,38.662973338 -76.384789149,38.663244587 -76.384945793,38.663527562 -76.385070524,38.663820127 -76.385162403,38.664120076 -76.385220734,38.664425144 -76.385245077,38.664733030 -76.385235248,38.665041411 -76.385191321,38.665347960 -76.385113337,38.665651490 -76.373003772,38.704058009 -76.372912532,38.704307774 -76.372798742,38.704550764 -76.372662666,38.704786613 -76.372505027,38.705014069 -76.372326662,38.705231924 -76.372127781,38.705439791 -76.365020061,38.712329503">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="93.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e28" from="n74" to="n24" priority="1" numLanes="1" speed="8.00" allow="ship" width="23.47" spreadType="right" shape="-76.365125031,38.712395988 -76.372234295,38.705504771 -76.372437603,38.705292276 -76.372621283,38.705067929 -76.372783619,38.704833694 -76.372923750,38.704590816 -76.373040931,38.704340585 -76.373134202,38.704085258 -76.385244994,38.665674626 -76.385324714,38.665364336 -76.385369950,38.665048649 -76.385380071,38.664731076 -76.385355001,38.664414012 -76.385294931,38.664099850 -76.385200314,38.663790961 -76.385071863,38.663489674 -76.384910550,38.663198265 -76.384717591,38.662918930 -76.384494442,38.662653778 -76.384242788,38.662404810 -76.383965535,38.662174740 -76.344471409,38.632110532 -76.344219699,38.631902731 -76.343990943,38.631680565 -76.343785687,38.631444699 -76.343604585,38.631195735 -76.338281053,38.623140220">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="93.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e29" from="n24" to="n27" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.338084356,38.623130501 -76.335676099,38.629085757 -76.335576335,38.629371879 -76.335505666,38.629665591 -76.335465311,38.629962808 -76.335455607,38.630259340 -76.335464793,38.630754434 -76.335458551,38.630952459 -76.335432813,38.631147288 -76.335387666,38.631339932 -76.335323388,38.631529204 -76.335240376,38.631713936 -76.335139142,38.631892990 -76.335020309,38.632065262 -76.334884610,38.632229689 -76.334732882,38.632385258 -76.334564174,38.632532657 -76.317286328,38.646481146 -76.317035275,38.646668693 -76.316768661,38.646839104 -76.316486065,38.646992866 -76.316189176,38.647129059 -76.315879765,38.647246872 -76.315557095,38.647346398 -76.301159823,38.651289610 -76.300821613,38.651393874 -76.300492177,38.651519251 -76.300176066,38.651664195 -76.299875166,38.651827843 -76.299591273,38.652009217 -76.299328092,38.652205732 -76.289220587,38.660358099">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="577.6"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e29" from="n27" to="n24" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.289426573,38.660515128 -76.299530207,38.652365865 -76.299781327,38.652178355 -76.300048002,38.652007981 -76.300330653,38.651854259 -76.300627592,38.651718104 -76.300937049,38.651600331 -76.301259759,38.651500845 -76.315657068,38.647557621 -76.315995237,38.647453314 -76.316324626,38.647327894 -76.316640685,38.647182907 -76.316941526,38.647019217 -76.317225355,38.646837802 -76.317488466,38.646641247 -76.334774105,38.632686434 -76.334954118,38.632529157 -76.335119558,38.632359529 -76.335267520,38.632180242 -76.335397091,38.631992402 -76.335507474,38.631797166 -76.335597987,38.631595739 -76.335668072,38.631389363 -76.335717298,38.631179309 -76.335745362,38.630966874 -76.335752021,38.630755579 -76.335742835,38.630260592 -76.335752094,38.629977650 -76.335790000,38.629698460 -76.335856381,38.629422563 -76.335951572,38.629149554 -76.338358062,38.623198611">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="577.6"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e30" from="n28" to="n29" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.200436417,38.624709896 -76.211740244,38.641874882">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="648.5"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e30" from="n29" to="n28" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.211995431,38.641771487 -76.200691560,38.624606526">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="648.5"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e31" from="n21" to="n30" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.465108138,38.639005045 -76.487493192,38.656003562">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1048.3"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e31" from="n30" to="n21" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.487692998,38.655841723 -76.465307950,38.638843244">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1048.3"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e32" from="n29" to="n31" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.211791779,38.641918726 -76.250683859,38.660950949">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1577.4"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e32" from="n31" to="n29" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.250835910,38.660759818 -76.211943896,38.641727644">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1577.4"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e33" from="n29" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.211754518,38.641753991 -76.200919208,38.652666669">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2290.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e33" from="n23" to="n29" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.201145862,38.652805077 -76.211981157,38.641892379">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2290.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e34" from="n23" to="n32" priority="1" numLanes="1" speed="8.00" allow="ship" width="5.68" spreadType="right" shape="-76.201020840,38.652726940 -76.185758474,38.665009544 -76.185514619,38.665221928 -76.185292733,38.665448955 -76.185094418,38.665689016 -76.184920914,38.665940611 -76.184773307,38.666202168 -76.184652520,38.666472050 -76.184559308,38.666748571 -76.184494313,38.667029752 -76.179864887,38.692826259 -76.179800197,38.693105941 -76.179707596,38.693380499 -76.179587602,38.693648464 -76.179440968,38.693908160 -76.179268609,38.694157965 -76.179071602,38.694396316 -76.178851180,38.694621723 -76.178608503,38.694832964 -76.171497485,38.700550364">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="22.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e34" from="n32" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="5.68" spreadType="right" shape="-76.171520883,38.700568237 -76.178632353,38.694850473 -76.178876326,38.694638102 -76.179098321,38.694411087 -76.179296733,38.694171036 -76.179470322,38.693919448 -76.179618003,38.693657898 -76.179738852,38.693388022 -76.179832115,38.693111505 -76.179897150,38.692830328 -76.184526564,38.667033819 -76.184591214,38.666754134 -76.184683765,38.666479572 -76.184803697,38.666211602 -76.184950258,38.665951898 -76.185122532,38.665702085 -76.185319442,38.665463724 -76.185539757,38.665238306 -76.185782314,38.665027051 -76.201044230,38.652744807">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="22.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e35" from="n33" to="n30" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.493098980,38.655739840 -76.487590766,38.655810032">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="747.3"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e35" from="n30" to="n33" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.487595425,38.656035253 -76.493103657,38.655965060">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="747.3"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e36" from="n30" to="n25" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.487590766,38.655810032 -76.415982258,38.656698933">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1257.9"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e36" from="n25" to="n30" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.415986693,38.656924162 -76.487595425,38.656035253">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1257.9"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e37" from="n25" to="n34" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.415840856,38.656813286 -76.415968445,38.663292166">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="656.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e37" from="n34" to="n25" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.416255711,38.663288688 -76.416128096,38.656809808">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="656.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e38" from="n27" to="n31" priority="1" numLanes="1" speed="8.00" allow="ship" width="17.40" spreadType="right" shape="-76.289322877,38.660397416 -76.250759203,38.660816185">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="69.6"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e38" from="n31" to="n27" priority="1" numLanes="1" speed="8.00" allow="ship" width="17.40" spreadType="right" shape="-76.250760567,38.660894581 -76.289324283,38.660475811">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="69.6"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e39" from="n31" to="n35" priority="1" numLanes="1" speed="8.00" allow="ship" width="38.48" spreadType="right" shape="-76.250649919,38.660846430 -76.245981190,38.696082264 -76.245957296,38.696379482 -76.245964278,38.696678999 -76.246002231,38.696977086 -76.246070907,38.697271780 -76.246169853,38.697561138 -76.246298417,38.697843255 -76.246455754,38.698116272 -76.246640826,38.698378391 -76.246852416,38.698627884 -76.247087737,38.698861726 -76.258975308,38.709733811 -76.259091319,38.709849461 -76.259193138,38.709970851 -76.259281484,38.710098555 -76.259355724,38.710231657 -76.259415326,38.710369204 -76.259459861,38.710510209 -76.259489011,38.710653660 -76.259502566,38.710798529 -76.259500430,38.710943778 -76.259482616,38.711088364 -76.259449254,38.711231250 -76.259399965,38.711373186 -76.254502676,38.723432571">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="153.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e39" from="n35" to="n31" priority="1" numLanes="1" speed="8.00" allow="ship" width="38.48" spreadType="right" shape="-76.254713564,38.723485136 -76.259612242,38.711422244 -76.259665222,38.711269675 -76.259701959,38.711112334 -76.259721574,38.710953122 -76.259723927,38.710793180 -76.259709000,38.710633656 -76.259676900,38.710475694 -76.259627859,38.710320425 -76.259562228,38.710168965 -76.259480478,38.710022398 -76.259383194,38.709881776 -76.259271075,38.709748106 -76.259146374,38.709623794 -76.247258669,38.698751610 -76.247031692,38.698526060 -76.246830049,38.698288296 -76.246653676,38.698038499 -76.246503735,38.697778317 -76.246381214,38.697509462 -76.246286919,38.697233707 -76.246221471,38.696952867 -76.246185301,38.696668792 -76.246178646,38.696383355 -76.246201692,38.696096677 -76.250869850,38.660864337">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="153.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e40" from="n34" to="n36" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.416109860,38.663177813 -76.394073862,38.663442566">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="583.1"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e40" from="n36" to="n34" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.394078229,38.663667796 -76.416114296,38.663403041">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="583.1"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e41" from="n34" to="n37" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.415974907,38.663323871 -76.430478104,38.699869600">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="424.2"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e41" from="n37" to="n34" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.430752570,38.699802675 -76.416249248,38.663256982">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="424.2"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e42" from="n37" to="n38" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.430472052,38.699844917 -76.433918289,38.734364588">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1053.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e42" from="n38" to="n37" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.434204996,38.734347018 -76.430758623,38.699827358">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1053.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e43" from="n74" to="n39" priority="1" numLanes="1" speed="8.00" allow="ship" width="20.44" spreadType="right" shape="-76.365023627,38.712388275 -76.366065743,38.713614041 -76.366305597,38.713618756 -76.366511502,38.713635773 -76.366715012,38.713665627 -76.366914826,38.713708129 -76.367109666,38.713763006 -76.367298285,38.713829908 -76.367479477,38.713908406 -76.367652082,38.713997998 -76.367814997,38.714098111 -76.367967179,38.714208105 -76.368107654,38.714327275 -76.368236250,38.714455586 -76.387141074,38.734948469">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="81.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e43" from="n39" to="n74" priority="1" numLanes="1" speed="8.00" allow="ship" width="20.44" spreadType="right" shape="-76.387236376,38.734894513 -76.368330163,38.714400152 -76.368197209,38.714267494 -76.368050349,38.714142907 -76.367891250,38.714027914 -76.367720931,38.713923251 -76.367540481,38.713829587 -76.367351055,38.713747522 -76.367153863,38.713677580 -76.366950168,38.713620208 -76.366741272,38.713575775 -76.366528512,38.713544563 -76.366313249,38.713526773 -76.366129732,38.713523165 -76.365121465,38.712337215">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="81.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e44" from="n26" to="n40" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.359185209,38.717889794 -76.356469390,38.720081471">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="534.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e44" from="n40" to="n26" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.356675695,38.720238375 -76.359391513,38.718046693">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="534.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e45" from="n40" to="n41" priority="1" numLanes="1" speed="8.00" allow="ship" width="7.43" spreadType="right" shape="-76.356572226,38.720143180 -76.351058744,38.720207032">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="29.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e45" from="n41" to="n40" priority="1" numLanes="1" speed="8.00" allow="ship" width="7.43" spreadType="right" shape="-76.351059375,38.720240518 -76.356572859,38.720176666">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="29.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e46" from="n38" to="n39" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.434059390,38.734243192 -76.387186546,38.734808877">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1943.6"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e46" from="n39" to="n38" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.387190903,38.735034105 -76.434063894,38.734468415">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1943.6"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e47" from="n38" to="n42" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.433917868,38.734357567 -76.434004248,38.738676730">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1147.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e47" from="n42" to="n38" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.434291813,38.738673202 -76.434205417,38.734354039">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1147.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e48" from="n39" to="n43" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.387085518,38.734843067 -76.384369944,38.737035383">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1319.4"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e48" from="n43" to="n39" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.384576359,38.737192235 -76.387291932,38.734999915">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1319.4"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e49" from="n43" to="n44" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.384406905,38.737013846 -76.373460200,38.741463235">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="306.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e49" from="n44" to="n43" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.373592672,38.741663174 -76.384539398,38.737213773">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="306.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e50" from="n45" to="n46" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.66" spreadType="right" shape="-76.541680410,38.737261737 -76.538923239,38.737298073">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="78.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e50" from="n46" to="n45" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.66" spreadType="right" shape="-76.538925140,38.737386646 -76.541682314,38.737350310">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="78.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e51" from="n46" to="n47" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.66" spreadType="right" shape="-76.538883534,38.737311570 -76.536172628,38.739507321">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="78.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e51" from="n47" to="n46" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.66" spreadType="right" shape="-76.536253938,38.739568901 -76.538964844,38.737373148">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="78.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e52" from="n48" to="n42" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.467233680,38.738151674 -76.434145778,38.738562354">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="537.1"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e52" from="n42" to="n48" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.434150283,38.738787578 -76.467238289,38.738376894">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="537.1"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e53" from="n48" to="n47" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.467192703,38.738371686 -76.514865280,38.750144411 -76.515254720,38.750226315 -76.515654714,38.750282258 -76.516059354,38.750311203 -76.516465672,38.750312939 -76.516870690,38.750287453 -76.517271440,38.750234932 -76.517664984,38.750155760 -76.518048437,38.750050519 -76.518418989,38.749919979 -76.518773923,38.749765097 -76.519108083,38.749588360 -76.536298816,38.739628644">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="535.0"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e53" from="n47" to="n48" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.536127750,38.739447578 -76.518941988,38.749404400 -76.518623144,38.749573036 -76.518289741,38.749718522 -76.517941668,38.749841143 -76.517581476,38.749940001 -76.517211805,38.750014370 -76.516835366,38.750063705 -76.516454917,38.750087645 -76.516073247,38.750086014 -76.515693155,38.750058824 -76.515317425,38.750006275 -76.514945836,38.749928125 -76.467279265,38.738156882">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="535.0"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e54" from="n42" to="n49" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.434010914,38.738641029 -76.431548294,38.744743764 -76.431449720,38.745026718 -76.431379632,38.745317114 -76.431339534,38.745608724 -76.429195779,38.770433969 -76.429159736,38.770700251 -76.429098432,38.770961507 -76.429011932,38.771218359 -76.428900737,38.771469319 -76.428764399,38.771714900 -76.426477074,38.775440260">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1071.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e54" from="n49" to="n42" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.426736421,38.775537841 -76.429026107,38.771808613 -76.429168992,38.771551236 -76.429287365,38.771284073 -76.429379449,38.771010638 -76.429444710,38.770732514 -76.429482483,38.770453442 -76.431626122,38.745628387 -76.431664381,38.745350141 -76.431730217,38.745077359 -76.431824273,38.744807373 -76.434285147,38.738708903">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1071.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e55" from="n49" to="n50" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.426465244,38.775468688 -76.423960714,38.786132077 -76.423917596,38.786294110 -76.423864793,38.786454376 -76.416074030,38.807986240">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="904.0"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e55" from="n50" to="n49" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.416351019,38.808047614 -76.424142625,38.786513186 -76.424197963,38.786345225 -76.424243150,38.786175413 -76.426748251,38.775509413">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="904.0"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e56" from="n51" to="n52" priority="1" numLanes="1" speed="8.00" allow="ship" width="11.79" spreadType="right" shape="-76.208843707,38.790886825 -76.207082844,38.792301810 -76.206906490,38.792455127 -76.206745644,38.792619214 -76.206601743,38.792792671 -76.206475674,38.792974429 -76.206368216,38.793163368 -76.206280030,38.793358322 -76.206211660,38.793558091 -76.206163528,38.793761441 -76.206135932,38.793967120 -76.206129058,38.794173338 -76.206137420,38.794669445 -76.206157301,38.794960466 -76.206207088,38.795249825 -76.206286425,38.795535118 -76.206394601,38.795813988 -76.208661196,38.800909801 -76.208791783,38.801170468 -76.208947984,38.801422931 -76.209128626,38.801665205 -76.209332631,38.801895843 -76.209558782,38.802113468 -76.209805278,38.802316410 -76.210424583,38.802788355 -76.210533958,38.802878890 -76.210632966,38.802975754 -76.210721414,38.803078685 -76.210798697,38.803186979 -76.210864288,38.803299898 -76.210917739,38.803416669 -76.210958684,38.803536495 -76.210986843,38.803658558 -76.211002024,38.803782023 -76.211004124,38.803906047 -76.210993127,38.804029784 -76.210969110,38.804152387 -76.210932235,38.804273020 -76.210882756,38.804390858 -76.210821009,38.804505096 -76.210747416,38.804614954 -76.210662481,38.804719682 -76.210566783,38.804818564 -76.210460507,38.804911333 -76.210429850,38.804935965 -76.210186546,38.805147465 -76.209964792,38.805373664 -76.209766402,38.805612779 -76.209592598,38.805863336 -76.209444453,38.806123790 -76.209322880,38.806392536 -76.209228629,38.806667917 -76.209162281,38.806948236 -76.209124246,38.807231763 -76.209114775,38.807516229 -76.209148199,38.809493244 -76.209166750,38.809772848 -76.209212918,38.810051007 -76.209286393,38.810325547 -76.209386737,38.810594830 -76.209513352,38.810857249 -76.209665204,38.811110771 -76.217668116,38.823227762">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="47.2"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e56" from="n52" to="n51" priority="1" numLanes="1" speed="8.00" allow="ship" width="11.79" spreadType="right" shape="-76.217728428,38.823203381 -76.209726110,38.811087305 -76.209575929,38.810836571 -76.209451167,38.810577994 -76.209352291,38.810312653 -76.209279891,38.810042132 -76.209234399,38.809768045 -76.209216052,38.809491515 -76.209182661,38.807516570 -76.209192027,38.807235232 -76.209229506,38.806955855 -76.209294882,38.806679640 -76.209387753,38.806408290 -76.209507547,38.806143478 -76.209653523,38.805886836 -76.209824782,38.805639947 -76.210020268,38.805404332 -76.210238776,38.805181445 -76.210479403,38.804972271 -76.210510110,38.804947599 -76.210619196,38.804852376 -76.210718283,38.804749993 -76.210806227,38.804641556 -76.210882426,38.804527807 -76.210946360,38.804409522 -76.210997592,38.804287511 -76.211035772,38.804162605 -76.211060640,38.804035659 -76.211072026,38.803907540 -76.211069852,38.803779123 -76.211054133,38.803651285 -76.211024976,38.803524899 -76.210982581,38.803400829 -76.210927237,38.803279922 -76.210859323,38.803163004 -76.210779302,38.803050874 -76.210687722,38.802944298 -76.210585207,38.802844003 -76.210472940,38.802751074 -76.209853569,38.802279080 -76.209609784,38.802078369 -76.209386943,38.801863929 -76.209185924,38.801636668 -76.209007926,38.801397941 -76.208854012,38.801149174 -76.208724861,38.800891373 -76.206459141,38.795797540 -76.206352156,38.795521737 -76.206273980,38.795240620 -76.206224921,38.794955497 -76.206205259,38.794667676 -76.206196932,38.794173680 -76.206203701,38.793970591 -76.206230740,38.793769062 -76.206277900,38.793569815 -76.206344890,38.793374078 -76.206431296,38.793183057 -76.206536587,38.792997931 -76.206660111,38.792819841 -76.206801108,38.792649884 -76.206958709,38.792489108 -76.207132388,38.792338117 -76.208892320,38.790923878">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="47.2"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e57" from="n53" to="n54" priority="1" numLanes="1" speed="8.00" allow="ship" width="30.21" spreadType="right" shape="-76.371798504,38.799906517 -76.371839918,38.802066132">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="120.8"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e57" from="n54" to="n53" priority="1" numLanes="1" speed="8.00" allow="ship" width="30.21" spreadType="right" shape="-76.372013821,38.802064090 -76.371972403,38.799904475">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="120.8"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e58" from="n55" to="n54" priority="1" numLanes="1" speed="8.00" allow="ship" width="12.03" spreadType="right" shape="-76.366350850,38.799994588 -76.371911855,38.802089519">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="48.1"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e58" from="n54" to="n55" priority="1" numLanes="1" speed="8.00" allow="ship" width="12.03" spreadType="right" shape="-76.371941885,38.802040704 -76.366380883,38.799945775">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="48.1"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e59" from="n54" to="n56" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.371826634,38.802145936 -76.377429549,38.806400208">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="487.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e59" from="n56" to="n54" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.377630019,38.806238549 -76.372027105,38.801984287">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="487.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e60" from="n56" to="n57" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.377420609,38.806392775 -76.390846666,38.818616830 -76.391112015,38.818839126 -76.391402075,38.819045125 -76.391712845,38.819231727 -76.392042212,38.819397664 -76.392385314,38.819540713 -76.402646362,38.823401980">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="652.9"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e60" from="n57" to="n56" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.402771166,38.823198988 -76.392515492,38.819339745 -76.392188116,38.819203253 -76.391878728,38.819047382 -76.391586809,38.818872099 -76.391314343,38.818678595 -76.391061155,38.818466489 -76.377638960,38.806245981">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="652.9"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e61" from="n56" to="n58" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.377438183,38.806232502 -76.363887120,38.814978423 -76.363716541,38.815094011 -76.317467466,38.847969656">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="208.8"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e61" from="n58" to="n56" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.317661142,38.848136392 -76.363907662,38.815262499 -76.364072992,38.815150467 -76.377621386,38.806406254">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="208.8"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e62" from="n50" to="n59" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.416154237,38.808119905 -76.452297703,38.820636641">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="751.7"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e62" from="n59" to="n50" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.452414192,38.820430652 -76.416270812,38.807913950">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="751.7"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e63" from="n50" to="n57" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.416094113,38.807952893 -76.402590339,38.823236437">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="904.0"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e63" from="n57" to="n50" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.402827189,38.823364531 -76.416330936,38.808080961">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="904.0"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e64" from="n59" to="n60" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.452220547,38.820495382 -76.424115238,38.881306653 -76.423998728,38.881594967 -76.423912164,38.881892024 -76.423857019,38.882193625 -76.423833662,38.882497743 -76.423842252,38.882802334 -76.423882731,38.883105352 -76.423954827,38.883404760 -76.424058057,38.883698547 -76.424191727,38.883984738 -76.424354939,38.884261411 -76.424546597,38.884526705 -76.424765413,38.884778839 -76.425009917,38.885016118 -76.425276430,38.885235271 -76.428750169,38.887866628">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="751.7"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e64" from="n60" to="n59" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.428950743,38.887704881 -76.425481247,38.885076744 -76.425226950,38.884867635 -76.424997276,38.884644750 -76.424791732,38.884407910 -76.424611698,38.884158707 -76.424458385,38.883898817 -76.424332822,38.883629985 -76.424235852,38.883354018 -76.424168128,38.883072770 -76.424130103,38.882788132 -76.424122033,38.882502016 -76.424143972,38.882216345 -76.424195772,38.881933038 -76.424277084,38.881653998 -76.424388253,38.881378899 -76.452491349,38.820571910">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="751.7"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e65" from="n52" to="n61" priority="1" numLanes="1" speed="8.00" allow="ship" width="6.34" spreadType="right" shape="-76.217685530,38.823225808 -76.230024628,38.832622535 -76.230290436,38.832842724 -76.230531359,38.833079401 -76.230745949,38.833331104 -76.230932683,38.833596044 -76.231090234,38.833872342 -76.231217483,38.834158034 -76.231313525,38.834451092 -76.231377679,38.834749434 -76.231409489,38.835050941 -76.231408727,38.835353473 -76.231375366,38.835655180 -76.229211238,38.848761016 -76.229180798,38.849016323 -76.229173580,38.849272676 -76.229299112,38.856564844 -76.229320633,38.856867936 -76.229374655,38.857168846 -76.229460777,38.857465151 -76.229578391,38.857754760 -76.229726669,38.858035633 -76.229904565,38.858305788 -76.230110620,38.858563065 -76.245711712,38.876331223 -76.245930044,38.876559905 -76.246171010,38.876774624 -76.246432894,38.876973818 -76.246714063,38.877156243 -76.247012471,38.877320601 -76.254603239,38.881159758">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="25.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e65" from="n61" to="n52" priority="1" numLanes="1" speed="8.00" allow="ship" width="6.34" spreadType="right" shape="-76.254623098,38.881135767 -76.247032937,38.877296917 -76.246736300,38.877133534 -76.246457353,38.876952551 -76.246197539,38.876754932 -76.245958477,38.876541909 -76.245741440,38.876314584 -76.230141187,38.858547391 -76.229936354,38.858291640 -76.229759865,38.858023620 -76.229612759,38.857744968 -76.229496074,38.857457647 -76.229410633,38.857163685 -76.229357037,38.856865153 -76.229335644,38.856563859 -76.229210127,38.849272798 -76.229217303,38.849017966 -76.229247561,38.848764173 -76.231411699,38.835658242 -76.231445259,38.835354734 -76.231446026,38.835049792 -76.231413963,38.834745883 -76.231349298,38.834445164 -76.231252490,38.834149771 -76.231124227,38.833861803 -76.230965421,38.833583304 -76.230777200,38.833316253 -76.230560900,38.833062545 -76.230318058,38.832823983 -76.230050663,38.832602479 -76.217711013,38.823205335">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="25.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e66" from="n52" to="n62" priority="1" numLanes="1" speed="8.00" allow="ship" width="7.88" spreadType="right" shape="-76.217684416,38.823201514 -76.208574617,38.828695371 -76.208276242,38.828891506 -76.207999698,38.829106860 -76.207747316,38.829339662 -76.207520888,38.829588260 -76.207322023,38.829850887 -76.207152134,38.830125678 -76.207012426,38.830410683 -76.206903894,38.830703876 -76.206827307,38.831003177 -76.206783210,38.831306458 -76.206771932,38.831611192 -76.206862193,38.836955507 -76.206852800,38.837237362 -76.206815207,38.837517425 -76.206749635,38.837794318 -76.206656487,38.838066333 -76.206536338,38.838331794 -76.206389927,38.838589064 -76.206218158,38.838836556 -76.206022089,38.839072745 -76.205802929,38.839296174 -76.205561730,38.839505725 -76.204787722,38.840127254 -76.204551950,38.840331581 -76.204336458,38.840549604 -76.204142783,38.840779808 -76.203972046,38.841020861 -76.203825416,38.841271061 -76.196493696,38.855149801 -76.196364810,38.855424772 -76.196264668,38.855707341 -76.196194087,38.855995317 -76.196153528,38.856286814 -76.196143270,38.856579562 -76.196148969,38.856919727 -76.196142152,38.857123333 -76.196114973,38.857325546 -76.196067586,38.857525468 -76.196000283,38.857721867 -76.195913480,38.857913531 -76.195807711,38.858099280 -76.195683628,38.858277967 -76.195541996,38.858448491 -76.195383689,38.858609801 -76.195209384,38.858761162 -76.194780067,38.859105737 -76.194518488,38.859299818 -76.194238585,38.859477034 -76.193941761,38.859636532 -76.193629845,38.859777329 -76.193304760,38.859898556 -76.192968512,38.859999467 -76.192623173,38.860079439 -76.192270873,38.860137979 -76.191913784,38.860174726 -76.191553663,38.860189471 -76.189848413,38.860206858 -76.189487922,38.860199460 -76.189129728,38.860170007 -76.188775595,38.860118669 -76.188427706,38.860045766 -76.188088206,38.859951744 -76.187759188,38.859837186 -76.187442681,38.859702796 -76.187140638,38.859549404 -76.186854919,38.859377955 -76.186586956,38.859189273 -76.185156687,38.858099652">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="31.5"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e66" from="n62" to="n52" priority="1" numLanes="1" speed="8.00" allow="ship" width="7.88" spreadType="right" shape="-76.185125000,38.858125079 -76.186555907,38.859215187 -76.186825859,38.859405269 -76.187114408,38.859578416 -76.187419444,38.859733328 -76.187739086,38.859869049 -76.188071364,38.859984743 -76.188414227,38.860079696 -76.188765563,38.860153322 -76.189123205,38.860205167 -76.189484947,38.860234913 -76.189848113,38.860242366 -76.191555147,38.860224961 -76.191917940,38.860210106 -76.192278567,38.860172995 -76.192634357,38.860113875 -76.192983117,38.860033111 -76.193322697,38.859931200 -76.193651002,38.859808772 -76.193966008,38.859666580 -76.194265773,38.859505502 -76.194548449,38.859326530 -76.194811968,38.859131009 -76.195242530,38.858785435 -76.195418626,38.858632520 -76.195579105,38.858468997 -76.195722680,38.858296133 -76.195848465,38.858114994 -76.195955685,38.857926697 -76.196043679,38.857732402 -76.196111905,38.857533309 -76.196159942,38.857330644 -76.196187495,38.857125656 -76.196194381,38.856919959 -76.196188682,38.856579815 -76.196198864,38.856289224 -76.196239025,38.856000587 -76.196308914,38.855715436 -76.196408073,38.855435639 -76.196536010,38.855162693 -76.203867042,38.841285239 -76.204012592,38.841036882 -76.204181655,38.840798193 -76.204373430,38.840570247 -76.204586808,38.840354363 -76.204820843,38.840151540 -76.205594871,38.839529995 -76.205837859,38.839318890 -76.206059190,38.839093247 -76.206257202,38.838854719 -76.206430672,38.838604774 -76.206578533,38.838344956 -76.206699872,38.838076865 -76.206793943,38.837802155 -76.206860165,38.837522519 -76.206898129,38.837239681 -76.206907592,38.836955735 -76.206817328,38.831611472 -76.206828524,38.831308982 -76.206872188,38.831008676 -76.206948023,38.830712312 -76.207055490,38.830421995 -76.207193827,38.830139786 -76.207362050,38.829867690 -76.207558964,38.829607640 -76.207783170,38.829361481 -76.208033076,38.829130963 -76.208306907,38.828917722 -76.208603084,38.828723031 -76.217712127,38.823229629">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="31.5"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e67" from="n57" to="n63" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.402564809,38.823302213 -76.403073640,38.849217095">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="681.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e67" from="n63" to="n57" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.403361654,38.849213635 -76.402852719,38.823298755">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="681.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e68" from="n58" to="n61" priority="1" numLanes="1" speed="8.00" allow="ship" width="25.30" spreadType="right" shape="-76.317540266,38.847999231 -76.284862923,38.856923022 -76.284554626,38.857016878 -76.284255612,38.857127585 -76.280145587,38.858791178 -76.279795657,38.858948169 -76.279463089,38.859128920 -76.279151741,38.859331465 -76.278863943,38.859554288 -76.278601846,38.859795722 -76.278368327,38.860052955 -76.268462210,38.872028396 -76.268291255,38.872220830 -76.268105231,38.872403327 -76.267903450,38.872576561 -76.260571622,38.878468784 -76.260305799,38.878665872 -76.260021716,38.878844907 -76.259720146,38.879005520 -76.259401764,38.879147239 -76.254579672,38.881097150">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="101.2"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e68" from="n61" to="n58" priority="1" numLanes="1" speed="8.00" allow="ship" width="25.30" spreadType="right" shape="-76.254646665,38.881198375 -76.259471366,38.879247408 -76.259797395,38.879102284 -76.260108662,38.878936506 -76.260401880,38.878751714 -76.260674088,38.878549892 -76.268009632,38.872654676 -76.268216257,38.872477283 -76.268408261,38.872288919 -76.268583321,38.872091863 -76.278489016,38.860116909 -76.278717058,38.859865709 -76.278970988,38.859631797 -76.279249819,38.859415917 -76.279551466,38.859219683 -76.279873672,38.859044563 -76.280215394,38.858891254 -76.284320327,38.857229722 -76.284612329,38.857121611 -76.284913397,38.857029955 -76.317588342,38.848106816">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="101.2"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e69" from="n63" to="n64" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.403074276,38.849204649 -76.398312423,38.888143066">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="681.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e69" from="n64" to="n63" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.398599320,38.888164506 -76.403361018,38.849226081">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="681.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e70" from="n60" to="n75" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.428841655,38.887898167 -76.459052729,38.889339017">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1680.9"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e70" from="n75" to="n60" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.459070236,38.889114189 -76.428859257,38.887673342">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1680.9"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e71" from="n60" to="n64" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.428848200,38.887673146 -76.398453663,38.888041176">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="817.9"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e71" from="n64" to="n60" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.398458080,38.888266397 -76.428852712,38.887898364">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="817.9"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e72" from="n64" to="n66" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.398352426,38.888075379 -76.396601471,38.889486397 -76.396337736,38.889717603 -76.396097931,38.889967180 -76.395885764,38.890231601 -76.395702730,38.890509002 -76.395550122,38.890797427 -76.395429014,38.891094840 -76.395340935,38.891396838 -76.390640606,38.911339948 -76.390590852,38.911604495 -76.390565567,38.911873201 -76.390565265,38.912142631 -76.390589947,38.912411371 -76.390639107,38.912675986 -76.393505432,38.924952518">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="610.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e72" from="n66" to="n64" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.393789105,38.924912097 -76.390923672,38.912639590 -76.390876763,38.912387101 -76.390853577,38.912134659 -76.390853860,38.911881568 -76.390877611,38.911629157 -76.390925083,38.911376733 -76.395623292,38.891442283 -76.395707333,38.891154127 -76.395821093,38.890874753 -76.395964445,38.890603824 -76.396136375,38.890343249 -76.396335672,38.890094867 -76.396560931,38.889860428 -76.396812577,38.889639818 -76.398559317,38.888232193">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="610.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e73" from="n75" to="n76" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.459028194,38.889117027 -76.433165091,38.893912998 -76.432811695,38.893974645 -76.432459216,38.894058994 -76.432116155,38.894164423 -76.431784572,38.894290300 -76.431466460,38.894435869 -76.431163729,38.894600254 -76.430878199,38.894782468 -76.430613606,38.894979908 -76.430247528,38.895275103 -76.430000259,38.895490829 -76.429773691,38.895722811 -76.429571111,38.895967968 -76.429393768,38.896224790 -76.429242755,38.896491694 -76.429119004,38.896767034 -76.429023279,38.897049112 -76.428956169,38.897336190 -76.428918089,38.897626498 -76.428909340,38.897916032 -76.429022753,38.903573335 -76.429043104,38.903862513 -76.429092807,38.904151746 -76.429171399,38.904437040 -76.429278397,38.904716636 -76.429413141,38.904988811 -76.429574800,38.905251885 -76.429762379,38.905504238 -76.429974720,38.905744314 -76.430210516,38.905970631 -76.430466356,38.906180193 -76.438955960,38.912607796 -76.439232104,38.912801006 -76.439529053,38.912978036 -76.439842867,38.913136316 -76.440171609,38.913274871 -76.440513253,38.913392847 -76.440865693,38.913489516 -76.441226755,38.913564282 -76.441594213,38.913616684 -76.441965802,38.913646399 -76.442336396,38.913653192 -76.445200891,38.913617761">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="292.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e73" from="n76" to="n75" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.445196323,38.913392546 -76.442337498,38.913427906 -76.441983889,38.913421425 -76.441634839,38.913393512 -76.441289669,38.913344288 -76.440950507,38.913274057 -76.440619444,38.913183251 -76.440298521,38.913072431 -76.439989718,38.912942280 -76.439694939,38.912793600 -76.439416000,38.912627308 -76.439152512,38.912442954 -76.430671041,38.906021521 -76.430426926,38.905821563 -76.430205432,38.905608973 -76.430005969,38.905383459 -76.429829766,38.905146412 -76.429677911,38.904899294 -76.429551339,38.904643627 -76.429450830,38.904380989 -76.429377003,38.904112999 -76.429330314,38.903841308 -76.429310894,38.903565383 -76.429197636,38.897916927 -76.429205983,38.897640662 -76.429241752,38.897367962 -76.429304791,38.897098295 -76.429394710,38.896833325 -76.429510954,38.896574685 -76.429652806,38.896323969 -76.429819393,38.896082723 -76.430009685,38.895852434 -76.430222511,38.895634523 -76.430458448,38.895428683 -76.430816699,38.895139799 -76.431069165,38.894951407 -76.431337378,38.894780244 -76.431621748,38.894625828 -76.431920568,38.894489088 -76.432232040,38.894370846 -76.432554296,38.894271810 -76.432885398,38.894192577 -76.433229742,38.894132508 -76.459094771,38.889336179">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="292.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e74" from="n65" to="n68" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.34" spreadType="right" shape="-76.464784785,38.889536745 -76.472778669,38.893557902 -76.473025976,38.893691478 -76.473260791,38.893837027 -76.473483534,38.893994808 -76.477397722,38.896956263 -76.477645530,38.897159064 -76.477871522,38.897375768 -76.478075062,38.897605660 -76.478254893,38.897847322 -76.478409908,38.898099265 -76.478539150,38.898359935 -76.478641822,38.898627726 -76.478717292,38.898900986 -76.478765092,38.899178030 -76.478784990,38.899458006 -76.478857466,38.902951283 -76.478877730,38.903236386 -76.478926706,38.903520216 -76.479004031,38.903800169 -76.479109229,38.904074518 -76.479241651,38.904341572 -76.479400482,38.904599684 -76.479584742,38.904847263 -76.479793295,38.905082782 -76.480024856,38.905304790 -76.480277240,38.905511297 -76.484522753,38.908722383">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="77.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e74" from="n68" to="n65" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.34" spreadType="right" shape="-76.484600323,38.908659770 -76.480356385,38.905449877 -76.480108539,38.905247084 -76.479882515,38.905030384 -76.479678948,38.904800496 -76.479499093,38.904558837 -76.479344060,38.904306896 -76.479214803,38.904046228 -76.479112120,38.903778438 -76.479036644,38.903505179 -76.478988838,38.903228135 -76.478968938,38.902948159 -76.478896457,38.899454882 -76.478876194,38.899169779 -76.478827222,38.898885949 -76.478749904,38.898605995 -76.478644716,38.898331646 -76.478512308,38.898064590 -76.478353496,38.897806476 -76.478169259,38.897558895 -76.477960734,38.897323372 -76.477729206,38.897101359 -76.477476859,38.896894845 -76.473559780,38.893931205 -76.473332960,38.893770535 -76.473092394,38.893621422 -76.472840559,38.893485400 -76.464845138,38.889463472">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="77.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e75" from="n76" to="n66" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.445159219,38.913396817 -76.393607951,38.924823953">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="292.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e75" from="n66" to="n76" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.393686586,38.925040662 -76.445237996,38.913613490">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="292.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e76" from="n66" to="n69" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.393506304,38.924908663 -76.385758906,38.953081557">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="610.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e76" from="n69" to="n66" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.386040942,38.953128862 -76.393788233,38.924955952">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="610.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e77" from="n69" to="n70" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.385799497,38.953186048 -76.408267033,38.970197375">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="818.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e77" from="n70" to="n69" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.408467881,38.970035660 -76.386000350,38.953024371">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="818.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e78" from="n69" to="n71" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.385774246,38.953049948 -76.367233946,38.978747245 -76.367080230,38.978979022 -76.366946886,38.979220535 -76.366835754,38.979468803 -76.366748063,38.979720659 -76.361694993,38.996563694">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="484.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="bridge" value="William P Lane Junior Memorial Bridge (South Span)"/>
    </edge>
    <edge id="-e78" from="n71" to="n69" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.361976038,38.996615049 -76.367027881,38.979775885 -76.367111553,38.979535570 -76.367215944,38.979302357 -76.367341201,38.979075490 -76.367487873,38.978854333 -76.386025602,38.953160471">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="484.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="bridge" value="William P Lane Junior Memorial Bridge (South Span)"/>
    </edge>
    <edge id="e79" from="n17" to="n72" priority="1" numLanes="1" speed="8.00" allow="ship" width="12.85" spreadType="right" shape="-76.338215533,38.621015205 -76.339242923,38.618911731">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="51.4"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e79" from="n72" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="12.85" spreadType="right" shape="-76.339173993,38.618891010 -76.338146601,38.620994484">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="51.4"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e80" from="n21" to="n73" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.465349895,38.638941668 -76.466118419,38.635114497">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="705.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e80" from="n73" to="n21" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.465834732,38.635079452 -76.465066193,38.638906621">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="705.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e81" from="n26" to="n74" priority="1" numLanes="1" speed="8.00" allow="ship" width="23.47" spreadType="right" shape="-76.359340848,38.718001488 -76.365125031,38.712395988">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="93.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e81" from="n74" to="n26" priority="1" numLanes="1" speed="8.00" allow="ship" width="23.47" spreadType="right" shape="-76.365020061,38.712329503 -76.359235874,38.717934998">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="93.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e82" from="n65" to="n75" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.464823706,38.889387694 -76.459070236,38.889114189">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1680.9"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e82" from="n75" to="n65" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.459052729,38.889339017 -76.464806217,38.889612522">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1680.9"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e83" from="n67" to="n76" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.451480552,38.913314571 -76.445196323,38.913392546">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="292.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e83" from="n76" to="n67" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-76.445200891,38.913617761 -76.451485140,38.913539786">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="292.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
</edges>
