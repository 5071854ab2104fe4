<?xml version="1.0" encoding="UTF-8"?>
<!-- enc2sumo: every waterway link as a pair of opposite edges; shapes in longitude,latitude -->
<edges>
    <edge id="e0" from="n0" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="29.34" spreadType="right" shape="-70.349236987,41.250728513 -70.346417586,41.252923326">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="117.3"/>
        <param key="vw.least_depth_m" value="20.00"/>
    </edge>
    <edge id="-e0" from="n1" to="n0" priority="1" numLanes="1" speed="8.00" allow="ship" width="29.34" spreadType="right" shape="-70.346543268,41.253015279 -70.349362668,41.250820463">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="117.3"/>
        <param key="vw.least_depth_m" value="20.00"/>
    </edge>
    <edge id="e1" from="n1" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.346437227,41.252861546 -70.313169311,41.260451859">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="589.8"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e1" from="n2" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.313255613,41.260667399 -70.346523628,41.253077059">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="589.8"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e2" from="n1" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.346331404,41.252964165 -70.345261689,41.270631371">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="589.8"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e2" from="n3" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.345559815,41.270641648 -70.346629450,41.252974440">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="589.8"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e3" from="n4" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="35.93" spreadType="right" shape="-70.275783685,41.254913167 -70.300485262,41.272651806">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="143.7"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e3" from="n5" to="n4" priority="1" numLanes="1" speed="8.00" allow="ship" width="35.93" spreadType="right" shape="-70.300633088,41.272534589 -70.275931516,41.254795981">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="143.7"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e4" from="n2" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.313155274,41.260663611 -70.345353607,41.270740507">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="621.4"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e4" from="n3" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.345467897,41.270532512 -70.313269650,41.260455647">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="621.4"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e5" from="n2" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.313093322,41.260491862 -70.303261822,41.270331703">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2344.9"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e5" from="n6" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.303500119,41.270467257 -70.313331602,41.260627396">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2344.9"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e6" from="n6" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.303277051,41.270480273 -70.326544583,41.287508857">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="3770.8"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="-e6" from="n7" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.326752415,41.287347231 -70.303484889,41.270318688">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="3770.8"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="e7" from="n6" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.303273885,41.270321077 -70.300452089,41.272514792">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="4282.0"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e7" from="n5" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.300666261,41.272671604 -70.303488056,41.270477883">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="4282.0"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e8" from="n3" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.345306886,41.270717339 -70.348700887,41.273199718">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="200.2"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e8" from="n8" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.348908619,41.273038053 -70.345514619,41.270555680">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="200.2"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e9" from="n3" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.345290686,41.270703356 -70.347729765,41.273196920">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="360.2"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e9" from="n9" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.347969901,41.273063221 -70.345530818,41.270569662">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="360.2"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e10" from="n5" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.300452089,41.272514792 -70.288222126,41.282020114">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2232.7"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e10" from="n10" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.288436301,41.282176948 -70.300666261,41.272671604">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2232.7"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e11" from="n11" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="30.06" spreadType="right" shape="-70.349280819,41.273045607 -70.348803360,41.273051203">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="120.3"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e11" from="n8" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="30.06" spreadType="right" shape="-70.348806147,41.273186568 -70.349283607,41.273180972">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="120.3"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e12" from="n8" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.348802436,41.273006319 -70.347847517,41.273017504">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="200.2"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e12" from="n9" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.347852149,41.273242637 -70.348807071,41.273231452">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="200.2"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e13" from="n9" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.347749131,41.273046991 -70.327025368,41.287339441">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="360.2"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="-e13" from="n12" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.327226767,41.287505636 -70.347950536,41.273213151">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="360.2"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="e14" from="n10" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.288209764,41.282166028 -70.317948356,41.312094434">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1033.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e14" from="n13" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.318187298,41.311959379 -70.288448662,41.282031034">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1033.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e15" from="n10" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="49.71" spreadType="right" shape="-70.288182135,41.282083651 -70.283926752,41.306008827 -70.283891926,41.306280602 -70.283883871,41.306553575 -70.283937235,41.309273372 -70.283935881,41.309315053 -70.283930495,41.309354337 -70.283921038,41.309393182 -70.283907568,41.309431347 -70.283890168,41.309468597 -70.283868945,41.309504704 -70.283844031,41.309539443 -70.283815579,41.309572602 -70.283783764,41.309603975 -70.283746834,41.309635007 -70.283513529,41.309816203">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="198.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e15" from="n14" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="49.71" spreadType="right" shape="-70.283726563,41.309972150 -70.283963930,41.309787798 -70.284012546,41.309746948 -70.284058532,41.309701599 -70.284099658,41.309653670 -70.284135670,41.309603456 -70.284166346,41.309551266 -70.284191497,41.309497422 -70.284210967,41.309442256 -70.284224637,41.309386109 -70.284232422,41.309329326 -70.284234203,41.309274456 -70.284180822,41.306554409 -70.284188509,41.306293876 -70.284221747,41.306034486 -70.288476292,41.282113411">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="198.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e16" from="n12" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.327123786,41.287309971 -70.326646219,41.287315477">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="3831.3"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="-e16" from="n7" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.326650780,41.287540611 -70.327128349,41.287535106">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="3831.3"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="e17" from="n7" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.326499375,41.287423278 -70.325445874,41.306170926">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2199.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e17" from="n15" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.325744207,41.306180460 -70.326797623,41.287432810">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2199.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e18" from="n15" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="25.89" spreadType="right" shape="-70.325540532,41.306217037 -70.344883473,41.320712498 -70.345016022,41.320815872 -70.349324649,41.324314076">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="103.6"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e18" from="n16" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="25.89" spreadType="right" shape="-70.349437992,41.324234739 -70.345128304,41.320735680 -70.344993593,41.320630619 -70.325649550,41.306134349">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="103.6"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e19" from="n15" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.325487870,41.306097312 -70.317960655,41.311948519">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1033.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e19" from="n13" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.318175000,41.312105294 -70.325702212,41.306254074">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1033.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e20" from="n14" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="26.75" spreadType="right" shape="-70.283621227,41.309954401 -70.290883228,41.309873179 -70.291126766,41.309862723 -70.291369945,41.309836720 -70.291609373,41.309795423 -70.291843361,41.309739125 -70.292070259,41.309668222 -70.292288466,41.309583215 -70.292495023,41.309485376 -70.292677759,41.309390525 -70.292942165,41.309262845 -70.293216083,41.309149192 -70.293499420,41.309049527 -70.293792159,41.308963929 -70.293898503,41.308935866 -70.294251920,41.308854471 -70.294611297,41.308795009 -70.294975848,41.308757513 -70.295344821,41.308742156 -70.310283412,41.308573054 -70.310653748,41.308579805 -70.311020679,41.308608321 -70.311383511,41.308658456 -70.311740010,41.308729900 -70.312087976,41.308822214 -70.312425265,41.308934827 -70.312749797,41.309067046 -70.313059573,41.309218056 -70.313352681,41.309386925 -70.313628485,41.309573404 -70.318026719,41.312790567">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="107.0"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e20" from="n17" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="26.75" spreadType="right" shape="-70.318137963,41.312704104 -70.313737478,41.309485298 -70.313454666,41.309294081 -70.313151582,41.309119464 -70.312831264,41.308963316 -70.312495687,41.308826597 -70.312146920,41.308710151 -70.311787112,41.308614696 -70.311418482,41.308540821 -70.311043301,41.308488980 -70.310663884,41.308459493 -70.310284137,41.308452571 -70.295339224,41.308621744 -70.294960624,41.308637501 -70.294583334,41.308676308 -70.294211399,41.308737847 -70.293848761,41.308821366 -70.293736876,41.308850892 -70.293436698,41.308938664 -70.293143722,41.309041720 -70.292860484,41.309159241 -70.292589359,41.309290164 -70.292407197,41.309384717 -70.292209168,41.309478517 -70.292002890,41.309558877 -70.291788397,41.309625903 -70.291567202,41.309679123 -70.291340865,41.309718162 -70.291110981,41.309742744 -70.290877496,41.309752768 -70.283618865,41.309833952">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="107.0"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e21" from="n14" to="n18" priority="1" numLanes="1" speed="8.00" allow="ship" width="29.74" spreadType="right" shape="-70.283556328,41.309847533 -70.283085651,41.310213080">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="119.0"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e21" from="n18" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="29.74" spreadType="right" shape="-70.283213087,41.310306367 -70.283683764,41.309940820">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="119.0"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e22" from="n13" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.317918531,41.312028616 -70.317933043,41.312749045">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="907.2"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e22" from="n17" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="-70.318231639,41.312745625 -70.318217124,41.312025197">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="907.2"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
</edges>
