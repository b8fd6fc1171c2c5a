<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 21:47:51.253826 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="/tmp/pytest-of-root/pytest-41/city0/city.net.xml"/>
    <output-trip-file value="/tmp/pytest-of-root/pytest-41/net-cache0/traffic/.trips.djv2hu3b/background.trips.xml"/>
    <prefix value="bg"/>
    <trip-attributes value="departLane=&quot;best&quot; departSpeed=&quot;max&quot;"/>
    <vehicle-class value="passenger"/>
    <fringe-factor value="1"/>
    <seed value="1"/>
    <end value="1800.0"/>
    <period value="1.0"/>
</configuration>
-->

<!-- generated on 2026-12-14T21:47:51.093191+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="/tmp/pytest-of-root/pytest-41/city0/city.net.xml"/>
        <route-files value="/tmp/pytest-of-root/pytest-41/net-cache0/traffic/.trips.djv2hu3b/background.trips.xml"/>
    </input>

    <output>
        <output-file value="routes.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="bg_passenger" vClass="passenger"/>
    <vehicle id="bg0" type="bg_passenger" depart="0.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1" type="bg_passenger" depart="1.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg2" type="bg_passenger" depart="2.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg3" type="bg_passenger" depart="3.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg4" type="bg_passenger" depart="4.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg5" type="bg_passenger" depart="5.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg6" type="bg_passenger" depart="6.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg7" type="bg_passenger" depart="7.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg8" type="bg_passenger" depart="8.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg9" type="bg_passenger" depart="9.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg10" type="bg_passenger" depart="10.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg11" type="bg_passenger" depart="11.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg12" type="bg_passenger" depart="12.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg13" type="bg_passenger" depart="13.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg14" type="bg_passenger" depart="14.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="bg15" type="bg_passenger" depart="15.00" departLane="best" departSpeed="max">
        <route edges="B0B1"/>
    </vehicle>
    <vehicle id="bg16" type="bg_passenger" depart="16.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg17" type="bg_passenger" depart="17.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg18" type="bg_passenger" depart="18.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg19" type="bg_passenger" depart="19.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg20" type="bg_passenger" depart="20.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg21" type="bg_passenger" depart="21.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg22" type="bg_passenger" depart="22.00" departLane="best" departSpeed="max">
        <route edges="C2D2"/>
    </vehicle>
    <vehicle id="bg23" type="bg_passenger" depart="23.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg24" type="bg_passenger" depart="24.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg25" type="bg_passenger" depart="25.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg26" type="bg_passenger" depart="26.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg27" type="bg_passenger" depart="27.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg28" type="bg_passenger" depart="28.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg29" type="bg_passenger" depart="29.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg30" type="bg_passenger" depart="30.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg31" type="bg_passenger" depart="31.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg32" type="bg_passenger" depart="32.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg33" type="bg_passenger" depart="33.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg34" type="bg_passenger" depart="34.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg35" type="bg_passenger" depart="35.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg36" type="bg_passenger" depart="36.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg37" type="bg_passenger" depart="37.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg38" type="bg_passenger" depart="38.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3A2"/>
    </vehicle>
    <vehicle id="bg39" type="bg_passenger" depart="39.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg40" type="bg_passenger" depart="40.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg41" type="bg_passenger" depart="41.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg42" type="bg_passenger" depart="42.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg43" type="bg_passenger" depart="43.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3B2"/>
    </vehicle>
    <vehicle id="bg44" type="bg_passenger" depart="44.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg45" type="bg_passenger" depart="45.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg46" type="bg_passenger" depart="46.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0D1"/>
    </vehicle>
    <vehicle id="bg47" type="bg_passenger" depart="47.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg48" type="bg_passenger" depart="48.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg49" type="bg_passenger" depart="49.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg50" type="bg_passenger" depart="50.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg51" type="bg_passenger" depart="51.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg52" type="bg_passenger" depart="52.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg53" type="bg_passenger" depart="53.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg54" type="bg_passenger" depart="54.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg55" type="bg_passenger" depart="55.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg56" type="bg_passenger" depart="56.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg57" type="bg_passenger" depart="57.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg58" type="bg_passenger" depart="58.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg59" type="bg_passenger" depart="59.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg60" type="bg_passenger" depart="60.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="bg61" type="bg_passenger" depart="61.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg62" type="bg_passenger" depart="62.00" departLane="best" departSpeed="max">
        <route edges="A0A1"/>
    </vehicle>
    <vehicle id="bg63" type="bg_passenger" depart="63.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg64" type="bg_passenger" depart="64.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg65" type="bg_passenger" depart="65.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg66" type="bg_passenger" depart="66.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg67" type="bg_passenger" depart="67.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg68" type="bg_passenger" depart="68.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg69" type="bg_passenger" depart="69.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3B2"/>
    </vehicle>
    <vehicle id="bg70" type="bg_passenger" depart="70.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B1"/>
    </vehicle>
    <vehicle id="bg71" type="bg_passenger" depart="71.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg72" type="bg_passenger" depart="72.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg73" type="bg_passenger" depart="73.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg74" type="bg_passenger" depart="74.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0D1"/>
    </vehicle>
    <vehicle id="bg75" type="bg_passenger" depart="75.00" departLane="best" departSpeed="max">
        <route edges="A0A1"/>
    </vehicle>
    <vehicle id="bg76" type="bg_passenger" depart="76.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg77" type="bg_passenger" depart="77.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg78" type="bg_passenger" depart="78.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg79" type="bg_passenger" depart="79.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg80" type="bg_passenger" depart="80.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg81" type="bg_passenger" depart="81.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg82" type="bg_passenger" depart="82.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg83" type="bg_passenger" depart="83.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg84" type="bg_passenger" depart="84.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg85" type="bg_passenger" depart="85.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg86" type="bg_passenger" depart="86.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg87" type="bg_passenger" depart="87.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg88" type="bg_passenger" depart="88.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B3"/>
    </vehicle>
    <vehicle id="bg89" type="bg_passenger" depart="89.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg90" type="bg_passenger" depart="90.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg91" type="bg_passenger" depart="91.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg92" type="bg_passenger" depart="92.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg93" type="bg_passenger" depart="93.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg94" type="bg_passenger" depart="94.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg95" type="bg_passenger" depart="95.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg96" type="bg_passenger" depart="96.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg97" type="bg_passenger" depart="97.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg98" type="bg_passenger" depart="98.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg99" type="bg_passenger" depart="99.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg100" type="bg_passenger" depart="100.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg101" type="bg_passenger" depart="101.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg102" type="bg_passenger" depart="102.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B2"/>
    </vehicle>
    <vehicle id="bg103" type="bg_passenger" depart="103.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg104" type="bg_passenger" depart="104.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg105" type="bg_passenger" depart="105.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg106" type="bg_passenger" depart="106.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg107" type="bg_passenger" depart="107.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg108" type="bg_passenger" depart="108.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg109" type="bg_passenger" depart="109.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg110" type="bg_passenger" depart="110.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg111" type="bg_passenger" depart="111.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg112" type="bg_passenger" depart="112.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg113" type="bg_passenger" depart="113.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg114" type="bg_passenger" depart="114.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg115" type="bg_passenger" depart="115.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C0"/>
    </vehicle>
    <vehicle id="bg116" type="bg_passenger" depart="116.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D2 D2D1 D1D2"/>
    </vehicle>
    <vehicle id="bg117" type="bg_passenger" depart="117.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg118" type="bg_passenger" depart="118.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg119" type="bg_passenger" depart="119.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg120" type="bg_passenger" depart="120.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0D1"/>
    </vehicle>
    <vehicle id="bg121" type="bg_passenger" depart="121.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg122" type="bg_passenger" depart="122.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg123" type="bg_passenger" depart="123.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg124" type="bg_passenger" depart="124.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg125" type="bg_passenger" depart="125.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg126" type="bg_passenger" depart="126.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg127" type="bg_passenger" depart="127.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg128" type="bg_passenger" depart="128.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg129" type="bg_passenger" depart="129.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="bg130" type="bg_passenger" depart="130.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg131" type="bg_passenger" depart="131.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg132" type="bg_passenger" depart="132.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg133" type="bg_passenger" depart="133.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A2 A2A3 A3A2"/>
    </vehicle>
    <vehicle id="bg134" type="bg_passenger" depart="134.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg135" type="bg_passenger" depart="135.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg136" type="bg_passenger" depart="136.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg137" type="bg_passenger" depart="137.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg138" type="bg_passenger" depart="138.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg139" type="bg_passenger" depart="139.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg140" type="bg_passenger" depart="140.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg141" type="bg_passenger" depart="141.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg142" type="bg_passenger" depart="142.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg143" type="bg_passenger" depart="143.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg144" type="bg_passenger" depart="144.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg145" type="bg_passenger" depart="145.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg146" type="bg_passenger" depart="146.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg147" type="bg_passenger" depart="147.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg148" type="bg_passenger" depart="148.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg149" type="bg_passenger" depart="149.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg150" type="bg_passenger" depart="150.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1"/>
    </vehicle>
    <vehicle id="bg151" type="bg_passenger" depart="151.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg152" type="bg_passenger" depart="152.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg153" type="bg_passenger" depart="153.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg154" type="bg_passenger" depart="154.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg155" type="bg_passenger" depart="155.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="bg156" type="bg_passenger" depart="156.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg157" type="bg_passenger" depart="157.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg158" type="bg_passenger" depart="158.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg159" type="bg_passenger" depart="159.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg160" type="bg_passenger" depart="160.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg161" type="bg_passenger" depart="161.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg162" type="bg_passenger" depart="162.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg163" type="bg_passenger" depart="163.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg164" type="bg_passenger" depart="164.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg165" type="bg_passenger" depart="165.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg166" type="bg_passenger" depart="166.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg167" type="bg_passenger" depart="167.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg168" type="bg_passenger" depart="168.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg169" type="bg_passenger" depart="169.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg170" type="bg_passenger" depart="170.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg171" type="bg_passenger" depart="171.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg172" type="bg_passenger" depart="172.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg173" type="bg_passenger" depart="173.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg174" type="bg_passenger" depart="174.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg175" type="bg_passenger" depart="175.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg176" type="bg_passenger" depart="176.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg177" type="bg_passenger" depart="177.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg178" type="bg_passenger" depart="178.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg179" type="bg_passenger" depart="179.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2B2 B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg180" type="bg_passenger" depart="180.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg181" type="bg_passenger" depart="181.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg182" type="bg_passenger" depart="182.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg183" type="bg_passenger" depart="183.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg184" type="bg_passenger" depart="184.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg185" type="bg_passenger" depart="185.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg186" type="bg_passenger" depart="186.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0 A0B0"/>
    </vehicle>
    <vehicle id="bg187" type="bg_passenger" depart="187.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg188" type="bg_passenger" depart="188.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg189" type="bg_passenger" depart="189.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg190" type="bg_passenger" depart="190.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg191" type="bg_passenger" depart="191.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg192" type="bg_passenger" depart="192.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg193" type="bg_passenger" depart="193.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg194" type="bg_passenger" depart="194.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg195" type="bg_passenger" depart="195.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg196" type="bg_passenger" depart="196.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg197" type="bg_passenger" depart="197.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg198" type="bg_passenger" depart="198.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg199" type="bg_passenger" depart="199.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg200" type="bg_passenger" depart="200.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg201" type="bg_passenger" depart="201.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg202" type="bg_passenger" depart="202.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg203" type="bg_passenger" depart="203.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg204" type="bg_passenger" depart="204.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg205" type="bg_passenger" depart="205.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg206" type="bg_passenger" depart="206.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg207" type="bg_passenger" depart="207.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg208" type="bg_passenger" depart="208.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg209" type="bg_passenger" depart="209.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg210" type="bg_passenger" depart="210.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg211" type="bg_passenger" depart="211.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg212" type="bg_passenger" depart="212.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg213" type="bg_passenger" depart="213.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg214" type="bg_passenger" depart="214.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg215" type="bg_passenger" depart="215.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg216" type="bg_passenger" depart="216.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg217" type="bg_passenger" depart="217.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg218" type="bg_passenger" depart="218.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bg219" type="bg_passenger" depart="219.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg220" type="bg_passenger" depart="220.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg221" type="bg_passenger" depart="221.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg222" type="bg_passenger" depart="222.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg223" type="bg_passenger" depart="223.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg224" type="bg_passenger" depart="224.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg225" type="bg_passenger" depart="225.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg226" type="bg_passenger" depart="226.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B2"/>
    </vehicle>
    <vehicle id="bg227" type="bg_passenger" depart="227.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg228" type="bg_passenger" depart="228.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg229" type="bg_passenger" depart="229.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg230" type="bg_passenger" depart="230.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg231" type="bg_passenger" depart="231.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg232" type="bg_passenger" depart="232.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg233" type="bg_passenger" depart="233.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg234" type="bg_passenger" depart="234.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg235" type="bg_passenger" depart="235.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg236" type="bg_passenger" depart="236.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg237" type="bg_passenger" depart="237.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg238" type="bg_passenger" depart="238.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C1"/>
    </vehicle>
    <vehicle id="bg239" type="bg_passenger" depart="239.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg240" type="bg_passenger" depart="240.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg241" type="bg_passenger" depart="241.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg242" type="bg_passenger" depart="242.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg243" type="bg_passenger" depart="243.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg244" type="bg_passenger" depart="244.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg245" type="bg_passenger" depart="245.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg246" type="bg_passenger" depart="246.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg247" type="bg_passenger" depart="247.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg248" type="bg_passenger" depart="248.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg249" type="bg_passenger" depart="249.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg250" type="bg_passenger" depart="250.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg251" type="bg_passenger" depart="251.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg252" type="bg_passenger" depart="252.00" departLane="best" departSpeed="max">
        <route edges="B3A3"/>
    </vehicle>
    <vehicle id="bg253" type="bg_passenger" depart="253.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg254" type="bg_passenger" depart="254.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg255" type="bg_passenger" depart="255.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg256" type="bg_passenger" depart="256.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg257" type="bg_passenger" depart="257.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg258" type="bg_passenger" depart="258.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="bg259" type="bg_passenger" depart="259.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg260" type="bg_passenger" depart="260.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg261" type="bg_passenger" depart="261.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg262" type="bg_passenger" depart="262.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg263" type="bg_passenger" depart="263.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg264" type="bg_passenger" depart="264.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg265" type="bg_passenger" depart="265.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0A1"/>
    </vehicle>
    <vehicle id="bg266" type="bg_passenger" depart="266.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg267" type="bg_passenger" depart="267.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg268" type="bg_passenger" depart="268.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg269" type="bg_passenger" depart="269.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg270" type="bg_passenger" depart="270.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg271" type="bg_passenger" depart="271.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg272" type="bg_passenger" depart="272.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg273" type="bg_passenger" depart="273.00" departLane="best" departSpeed="max">
        <route edges="C1D1"/>
    </vehicle>
    <vehicle id="bg274" type="bg_passenger" depart="274.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg275" type="bg_passenger" depart="275.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3C2"/>
    </vehicle>
    <vehicle id="bg276" type="bg_passenger" depart="276.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg277" type="bg_passenger" depart="277.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg278" type="bg_passenger" depart="278.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg279" type="bg_passenger" depart="279.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg280" type="bg_passenger" depart="280.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg281" type="bg_passenger" depart="281.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg282" type="bg_passenger" depart="282.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg283" type="bg_passenger" depart="283.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg284" type="bg_passenger" depart="284.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg285" type="bg_passenger" depart="285.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg286" type="bg_passenger" depart="286.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg287" type="bg_passenger" depart="287.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1C2"/>
    </vehicle>
    <vehicle id="bg288" type="bg_passenger" depart="288.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg289" type="bg_passenger" depart="289.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg290" type="bg_passenger" depart="290.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg291" type="bg_passenger" depart="291.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg292" type="bg_passenger" depart="292.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg293" type="bg_passenger" depart="293.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg294" type="bg_passenger" depart="294.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0D1"/>
    </vehicle>
    <vehicle id="bg295" type="bg_passenger" depart="295.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg296" type="bg_passenger" depart="296.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg297" type="bg_passenger" depart="297.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg298" type="bg_passenger" depart="298.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="bg299" type="bg_passenger" depart="299.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg300" type="bg_passenger" depart="300.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg301" type="bg_passenger" depart="301.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg302" type="bg_passenger" depart="302.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg303" type="bg_passenger" depart="303.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3C2"/>
    </vehicle>
    <vehicle id="bg304" type="bg_passenger" depart="304.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3C3 C3B3 B3A3 A3B3"/>
    </vehicle>
    <vehicle id="bg305" type="bg_passenger" depart="305.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg306" type="bg_passenger" depart="306.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg307" type="bg_passenger" depart="307.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg308" type="bg_passenger" depart="308.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg309" type="bg_passenger" depart="309.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg310" type="bg_passenger" depart="310.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg311" type="bg_passenger" depart="311.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg312" type="bg_passenger" depart="312.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg313" type="bg_passenger" depart="313.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg314" type="bg_passenger" depart="314.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg315" type="bg_passenger" depart="315.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="bg316" type="bg_passenger" depart="316.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg317" type="bg_passenger" depart="317.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="bg318" type="bg_passenger" depart="318.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0B0"/>
    </vehicle>
    <vehicle id="bg319" type="bg_passenger" depart="319.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg320" type="bg_passenger" depart="320.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C2"/>
    </vehicle>
    <vehicle id="bg321" type="bg_passenger" depart="321.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg322" type="bg_passenger" depart="322.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg323" type="bg_passenger" depart="323.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg324" type="bg_passenger" depart="324.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg325" type="bg_passenger" depart="325.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg326" type="bg_passenger" depart="326.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg327" type="bg_passenger" depart="327.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg328" type="bg_passenger" depart="328.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg329" type="bg_passenger" depart="329.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg330" type="bg_passenger" depart="330.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg331" type="bg_passenger" depart="331.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg332" type="bg_passenger" depart="332.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1"/>
    </vehicle>
    <vehicle id="bg333" type="bg_passenger" depart="333.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg334" type="bg_passenger" depart="334.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg335" type="bg_passenger" depart="335.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg336" type="bg_passenger" depart="336.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg337" type="bg_passenger" depart="337.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg338" type="bg_passenger" depart="338.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg339" type="bg_passenger" depart="339.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg340" type="bg_passenger" depart="340.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg341" type="bg_passenger" depart="341.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg342" type="bg_passenger" depart="342.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg343" type="bg_passenger" depart="343.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A1"/>
    </vehicle>
    <vehicle id="bg344" type="bg_passenger" depart="344.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg345" type="bg_passenger" depart="345.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg346" type="bg_passenger" depart="346.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg347" type="bg_passenger" depart="347.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg348" type="bg_passenger" depart="348.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg349" type="bg_passenger" depart="349.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg350" type="bg_passenger" depart="350.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg351" type="bg_passenger" depart="351.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="bg352" type="bg_passenger" depart="352.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg353" type="bg_passenger" depart="353.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg354" type="bg_passenger" depart="354.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg355" type="bg_passenger" depart="355.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg356" type="bg_passenger" depart="356.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg357" type="bg_passenger" depart="357.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg358" type="bg_passenger" depart="358.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg359" type="bg_passenger" depart="359.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg360" type="bg_passenger" depart="360.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg361" type="bg_passenger" depart="361.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="bg362" type="bg_passenger" depart="362.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg363" type="bg_passenger" depart="363.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg364" type="bg_passenger" depart="364.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg365" type="bg_passenger" depart="365.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg366" type="bg_passenger" depart="366.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A3"/>
    </vehicle>
    <vehicle id="bg367" type="bg_passenger" depart="367.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg368" type="bg_passenger" depart="368.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg369" type="bg_passenger" depart="369.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="bg370" type="bg_passenger" depart="370.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg371" type="bg_passenger" depart="371.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B1"/>
    </vehicle>
    <vehicle id="bg372" type="bg_passenger" depart="372.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B2"/>
    </vehicle>
    <vehicle id="bg373" type="bg_passenger" depart="373.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg374" type="bg_passenger" depart="374.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg375" type="bg_passenger" depart="375.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg376" type="bg_passenger" depart="376.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg377" type="bg_passenger" depart="377.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg378" type="bg_passenger" depart="378.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D3"/>
    </vehicle>
    <vehicle id="bg379" type="bg_passenger" depart="379.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg380" type="bg_passenger" depart="380.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg381" type="bg_passenger" depart="381.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg382" type="bg_passenger" depart="382.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg383" type="bg_passenger" depart="383.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg384" type="bg_passenger" depart="384.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg385" type="bg_passenger" depart="385.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg386" type="bg_passenger" depart="386.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="bg387" type="bg_passenger" depart="387.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg388" type="bg_passenger" depart="388.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg389" type="bg_passenger" depart="389.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B2"/>
    </vehicle>
    <vehicle id="bg390" type="bg_passenger" depart="390.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="bg391" type="bg_passenger" depart="391.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg392" type="bg_passenger" depart="392.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg393" type="bg_passenger" depart="393.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg394" type="bg_passenger" depart="394.00" departLane="best" departSpeed="max">
        <route edges="B1B2"/>
    </vehicle>
    <vehicle id="bg395" type="bg_passenger" depart="395.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg396" type="bg_passenger" depart="396.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg397" type="bg_passenger" depart="397.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg398" type="bg_passenger" depart="398.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D1"/>
    </vehicle>
    <vehicle id="bg399" type="bg_passenger" depart="399.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg400" type="bg_passenger" depart="400.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg401" type="bg_passenger" depart="401.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg402" type="bg_passenger" depart="402.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg403" type="bg_passenger" depart="403.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg404" type="bg_passenger" depart="404.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg405" type="bg_passenger" depart="405.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B2"/>
    </vehicle>
    <vehicle id="bg406" type="bg_passenger" depart="406.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg407" type="bg_passenger" depart="407.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg408" type="bg_passenger" depart="408.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg409" type="bg_passenger" depart="409.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg410" type="bg_passenger" depart="410.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg411" type="bg_passenger" depart="411.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg412" type="bg_passenger" depart="412.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0C0 C0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg413" type="bg_passenger" depart="413.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg414" type="bg_passenger" depart="414.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg415" type="bg_passenger" depart="415.00" departLane="best" departSpeed="max">
        <route edges="A1A2"/>
    </vehicle>
    <vehicle id="bg416" type="bg_passenger" depart="416.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg417" type="bg_passenger" depart="417.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg418" type="bg_passenger" depart="418.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg419" type="bg_passenger" depart="419.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg420" type="bg_passenger" depart="420.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg421" type="bg_passenger" depart="421.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg422" type="bg_passenger" depart="422.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg423" type="bg_passenger" depart="423.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg424" type="bg_passenger" depart="424.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg425" type="bg_passenger" depart="425.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0D1"/>
    </vehicle>
    <vehicle id="bg426" type="bg_passenger" depart="426.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg427" type="bg_passenger" depart="427.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg428" type="bg_passenger" depart="428.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg429" type="bg_passenger" depart="429.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg430" type="bg_passenger" depart="430.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg431" type="bg_passenger" depart="431.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0B0"/>
    </vehicle>
    <vehicle id="bg432" type="bg_passenger" depart="432.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg433" type="bg_passenger" depart="433.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg434" type="bg_passenger" depart="434.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg435" type="bg_passenger" depart="435.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg436" type="bg_passenger" depart="436.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg437" type="bg_passenger" depart="437.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg438" type="bg_passenger" depart="438.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg439" type="bg_passenger" depart="439.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg440" type="bg_passenger" depart="440.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg441" type="bg_passenger" depart="441.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg442" type="bg_passenger" depart="442.00" departLane="best" departSpeed="max">
        <route edges="B1B0"/>
    </vehicle>
    <vehicle id="bg443" type="bg_passenger" depart="443.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg444" type="bg_passenger" depart="444.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg445" type="bg_passenger" depart="445.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg446" type="bg_passenger" depart="446.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg447" type="bg_passenger" depart="447.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg448" type="bg_passenger" depart="448.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg449" type="bg_passenger" depart="449.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg450" type="bg_passenger" depart="450.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg451" type="bg_passenger" depart="451.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg452" type="bg_passenger" depart="452.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg453" type="bg_passenger" depart="453.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg454" type="bg_passenger" depart="454.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg455" type="bg_passenger" depart="455.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg456" type="bg_passenger" depart="456.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg457" type="bg_passenger" depart="457.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3A2"/>
    </vehicle>
    <vehicle id="bg458" type="bg_passenger" depart="458.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg459" type="bg_passenger" depart="459.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg460" type="bg_passenger" depart="460.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg461" type="bg_passenger" depart="461.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg462" type="bg_passenger" depart="462.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg463" type="bg_passenger" depart="463.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3C3 C3B3 B3C3"/>
    </vehicle>
    <vehicle id="bg464" type="bg_passenger" depart="464.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg465" type="bg_passenger" depart="465.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg466" type="bg_passenger" depart="466.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg467" type="bg_passenger" depart="467.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg468" type="bg_passenger" depart="468.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg469" type="bg_passenger" depart="469.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg470" type="bg_passenger" depart="470.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg471" type="bg_passenger" depart="471.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="bg472" type="bg_passenger" depart="472.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg473" type="bg_passenger" depart="473.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg474" type="bg_passenger" depart="474.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg475" type="bg_passenger" depart="475.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg476" type="bg_passenger" depart="476.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg477" type="bg_passenger" depart="477.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg478" type="bg_passenger" depart="478.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg479" type="bg_passenger" depart="479.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg480" type="bg_passenger" depart="480.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg481" type="bg_passenger" depart="481.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="bg482" type="bg_passenger" depart="482.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg483" type="bg_passenger" depart="483.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg484" type="bg_passenger" depart="484.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg485" type="bg_passenger" depart="485.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg486" type="bg_passenger" depart="486.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg487" type="bg_passenger" depart="487.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg488" type="bg_passenger" depart="488.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg489" type="bg_passenger" depart="489.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg490" type="bg_passenger" depart="490.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg491" type="bg_passenger" depart="491.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg492" type="bg_passenger" depart="492.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg493" type="bg_passenger" depart="493.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg494" type="bg_passenger" depart="494.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg495" type="bg_passenger" depart="495.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg496" type="bg_passenger" depart="496.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg497" type="bg_passenger" depart="497.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg498" type="bg_passenger" depart="498.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg499" type="bg_passenger" depart="499.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg500" type="bg_passenger" depart="500.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg501" type="bg_passenger" depart="501.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg502" type="bg_passenger" depart="502.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg503" type="bg_passenger" depart="503.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg504" type="bg_passenger" depart="504.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg505" type="bg_passenger" depart="505.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg506" type="bg_passenger" depart="506.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg507" type="bg_passenger" depart="507.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg508" type="bg_passenger" depart="508.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg509" type="bg_passenger" depart="509.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg510" type="bg_passenger" depart="510.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg511" type="bg_passenger" depart="511.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="bg512" type="bg_passenger" depart="512.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg513" type="bg_passenger" depart="513.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg514" type="bg_passenger" depart="514.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg515" type="bg_passenger" depart="515.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg516" type="bg_passenger" depart="516.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg517" type="bg_passenger" depart="517.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg518" type="bg_passenger" depart="518.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg519" type="bg_passenger" depart="519.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg520" type="bg_passenger" depart="520.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg521" type="bg_passenger" depart="521.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg522" type="bg_passenger" depart="522.00" departLane="best" departSpeed="max">
        <route edges="A0A1"/>
    </vehicle>
    <vehicle id="bg523" type="bg_passenger" depart="523.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg524" type="bg_passenger" depart="524.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg525" type="bg_passenger" depart="525.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg526" type="bg_passenger" depart="526.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg527" type="bg_passenger" depart="527.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0B0"/>
    </vehicle>
    <vehicle id="bg528" type="bg_passenger" depart="528.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg529" type="bg_passenger" depart="529.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C2"/>
    </vehicle>
    <vehicle id="bg530" type="bg_passenger" depart="530.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg531" type="bg_passenger" depart="531.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg532" type="bg_passenger" depart="532.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg533" type="bg_passenger" depart="533.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg534" type="bg_passenger" depart="534.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg535" type="bg_passenger" depart="535.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg536" type="bg_passenger" depart="536.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg537" type="bg_passenger" depart="537.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg538" type="bg_passenger" depart="538.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="bg539" type="bg_passenger" depart="539.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg540" type="bg_passenger" depart="540.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bg541" type="bg_passenger" depart="541.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg542" type="bg_passenger" depart="542.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg543" type="bg_passenger" depart="543.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C2"/>
    </vehicle>
    <vehicle id="bg544" type="bg_passenger" depart="544.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1"/>
    </vehicle>
    <vehicle id="bg545" type="bg_passenger" depart="545.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg546" type="bg_passenger" depart="546.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg547" type="bg_passenger" depart="547.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg548" type="bg_passenger" depart="548.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg549" type="bg_passenger" depart="549.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg550" type="bg_passenger" depart="550.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0C0 C0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg551" type="bg_passenger" depart="551.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg552" type="bg_passenger" depart="552.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B3"/>
    </vehicle>
    <vehicle id="bg553" type="bg_passenger" depart="553.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg554" type="bg_passenger" depart="554.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg555" type="bg_passenger" depart="555.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="bg556" type="bg_passenger" depart="556.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg557" type="bg_passenger" depart="557.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B0"/>
    </vehicle>
    <vehicle id="bg558" type="bg_passenger" depart="558.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg559" type="bg_passenger" depart="559.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg560" type="bg_passenger" depart="560.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg561" type="bg_passenger" depart="561.00" departLane="best" departSpeed="max">
        <route edges="D1C1"/>
    </vehicle>
    <vehicle id="bg562" type="bg_passenger" depart="562.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg563" type="bg_passenger" depart="563.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg564" type="bg_passenger" depart="564.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg565" type="bg_passenger" depart="565.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg566" type="bg_passenger" depart="566.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C1"/>
    </vehicle>
    <vehicle id="bg567" type="bg_passenger" depart="567.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C0"/>
    </vehicle>
    <vehicle id="bg568" type="bg_passenger" depart="568.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg569" type="bg_passenger" depart="569.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg570" type="bg_passenger" depart="570.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg571" type="bg_passenger" depart="571.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg572" type="bg_passenger" depart="572.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg573" type="bg_passenger" depart="573.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg574" type="bg_passenger" depart="574.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg575" type="bg_passenger" depart="575.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B2"/>
    </vehicle>
    <vehicle id="bg576" type="bg_passenger" depart="576.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg577" type="bg_passenger" depart="577.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A0"/>
    </vehicle>
    <vehicle id="bg578" type="bg_passenger" depart="578.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg579" type="bg_passenger" depart="579.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg580" type="bg_passenger" depart="580.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg581" type="bg_passenger" depart="581.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg582" type="bg_passenger" depart="582.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg583" type="bg_passenger" depart="583.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg584" type="bg_passenger" depart="584.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg585" type="bg_passenger" depart="585.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg586" type="bg_passenger" depart="586.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg587" type="bg_passenger" depart="587.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg588" type="bg_passenger" depart="588.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg589" type="bg_passenger" depart="589.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg590" type="bg_passenger" depart="590.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg591" type="bg_passenger" depart="591.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg592" type="bg_passenger" depart="592.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg593" type="bg_passenger" depart="593.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg594" type="bg_passenger" depart="594.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg595" type="bg_passenger" depart="595.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg596" type="bg_passenger" depart="596.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg597" type="bg_passenger" depart="597.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg598" type="bg_passenger" depart="598.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg599" type="bg_passenger" depart="599.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg600" type="bg_passenger" depart="600.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg601" type="bg_passenger" depart="601.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg602" type="bg_passenger" depart="602.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg603" type="bg_passenger" depart="603.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg604" type="bg_passenger" depart="604.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg605" type="bg_passenger" depart="605.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg606" type="bg_passenger" depart="606.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg607" type="bg_passenger" depart="607.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg608" type="bg_passenger" depart="608.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg609" type="bg_passenger" depart="609.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg610" type="bg_passenger" depart="610.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg611" type="bg_passenger" depart="611.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg612" type="bg_passenger" depart="612.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3A2"/>
    </vehicle>
    <vehicle id="bg613" type="bg_passenger" depart="613.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg614" type="bg_passenger" depart="614.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg615" type="bg_passenger" depart="615.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg616" type="bg_passenger" depart="616.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg617" type="bg_passenger" depart="617.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg618" type="bg_passenger" depart="618.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg619" type="bg_passenger" depart="619.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg620" type="bg_passenger" depart="620.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg621" type="bg_passenger" depart="621.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg622" type="bg_passenger" depart="622.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg623" type="bg_passenger" depart="623.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg624" type="bg_passenger" depart="624.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg625" type="bg_passenger" depart="625.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg626" type="bg_passenger" depart="626.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg627" type="bg_passenger" depart="627.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg628" type="bg_passenger" depart="628.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg629" type="bg_passenger" depart="629.00" departLane="best" departSpeed="max">
        <route edges="C2C3"/>
    </vehicle>
    <vehicle id="bg630" type="bg_passenger" depart="630.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg631" type="bg_passenger" depart="631.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg632" type="bg_passenger" depart="632.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg633" type="bg_passenger" depart="633.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg634" type="bg_passenger" depart="634.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg635" type="bg_passenger" depart="635.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg636" type="bg_passenger" depart="636.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg637" type="bg_passenger" depart="637.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg638" type="bg_passenger" depart="638.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg639" type="bg_passenger" depart="639.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg640" type="bg_passenger" depart="640.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg641" type="bg_passenger" depart="641.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg642" type="bg_passenger" depart="642.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg643" type="bg_passenger" depart="643.00" departLane="best" departSpeed="max">
        <route edges="B2B1"/>
    </vehicle>
    <vehicle id="bg644" type="bg_passenger" depart="644.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg645" type="bg_passenger" depart="645.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg646" type="bg_passenger" depart="646.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg647" type="bg_passenger" depart="647.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg648" type="bg_passenger" depart="648.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg649" type="bg_passenger" depart="649.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg650" type="bg_passenger" depart="650.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg651" type="bg_passenger" depart="651.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg652" type="bg_passenger" depart="652.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg653" type="bg_passenger" depart="653.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg654" type="bg_passenger" depart="654.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg655" type="bg_passenger" depart="655.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg656" type="bg_passenger" depart="656.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg657" type="bg_passenger" depart="657.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg658" type="bg_passenger" depart="658.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg659" type="bg_passenger" depart="659.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg660" type="bg_passenger" depart="660.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg661" type="bg_passenger" depart="661.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg662" type="bg_passenger" depart="662.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg663" type="bg_passenger" depart="663.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0B1"/>
    </vehicle>
    <vehicle id="bg664" type="bg_passenger" depart="664.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg665" type="bg_passenger" depart="665.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg666" type="bg_passenger" depart="666.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg667" type="bg_passenger" depart="667.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg668" type="bg_passenger" depart="668.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg669" type="bg_passenger" depart="669.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg670" type="bg_passenger" depart="670.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg671" type="bg_passenger" depart="671.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg672" type="bg_passenger" depart="672.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg673" type="bg_passenger" depart="673.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg674" type="bg_passenger" depart="674.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg675" type="bg_passenger" depart="675.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg676" type="bg_passenger" depart="676.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg677" type="bg_passenger" depart="677.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg678" type="bg_passenger" depart="678.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg679" type="bg_passenger" depart="679.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg680" type="bg_passenger" depart="680.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg681" type="bg_passenger" depart="681.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg682" type="bg_passenger" depart="682.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg683" type="bg_passenger" depart="683.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg684" type="bg_passenger" depart="684.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg685" type="bg_passenger" depart="685.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg686" type="bg_passenger" depart="686.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg687" type="bg_passenger" depart="687.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1C2"/>
    </vehicle>
    <vehicle id="bg688" type="bg_passenger" depart="688.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bg689" type="bg_passenger" depart="689.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg690" type="bg_passenger" depart="690.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg691" type="bg_passenger" depart="691.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg692" type="bg_passenger" depart="692.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg693" type="bg_passenger" depart="693.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg694" type="bg_passenger" depart="694.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg695" type="bg_passenger" depart="695.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg696" type="bg_passenger" depart="696.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg697" type="bg_passenger" depart="697.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg698" type="bg_passenger" depart="698.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg699" type="bg_passenger" depart="699.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg700" type="bg_passenger" depart="700.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg701" type="bg_passenger" depart="701.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg702" type="bg_passenger" depart="702.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg703" type="bg_passenger" depart="703.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg704" type="bg_passenger" depart="704.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg705" type="bg_passenger" depart="705.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg706" type="bg_passenger" depart="706.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg707" type="bg_passenger" depart="707.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg708" type="bg_passenger" depart="708.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg709" type="bg_passenger" depart="709.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg710" type="bg_passenger" depart="710.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg711" type="bg_passenger" depart="711.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg712" type="bg_passenger" depart="712.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg713" type="bg_passenger" depart="713.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg714" type="bg_passenger" depart="714.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg715" type="bg_passenger" depart="715.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg716" type="bg_passenger" depart="716.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg717" type="bg_passenger" depart="717.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg718" type="bg_passenger" depart="718.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg719" type="bg_passenger" depart="719.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg720" type="bg_passenger" depart="720.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="bg721" type="bg_passenger" depart="721.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg722" type="bg_passenger" depart="722.00" departLane="best" departSpeed="max">
        <route edges="C3D3"/>
    </vehicle>
    <vehicle id="bg723" type="bg_passenger" depart="723.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg724" type="bg_passenger" depart="724.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg725" type="bg_passenger" depart="725.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg726" type="bg_passenger" depart="726.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg727" type="bg_passenger" depart="727.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg728" type="bg_passenger" depart="728.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg729" type="bg_passenger" depart="729.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg730" type="bg_passenger" depart="730.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg731" type="bg_passenger" depart="731.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg732" type="bg_passenger" depart="732.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg733" type="bg_passenger" depart="733.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B2"/>
    </vehicle>
    <vehicle id="bg734" type="bg_passenger" depart="734.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg735" type="bg_passenger" depart="735.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg736" type="bg_passenger" depart="736.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg737" type="bg_passenger" depart="737.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3D2"/>
    </vehicle>
    <vehicle id="bg738" type="bg_passenger" depart="738.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg739" type="bg_passenger" depart="739.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg740" type="bg_passenger" depart="740.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0D1"/>
    </vehicle>
    <vehicle id="bg741" type="bg_passenger" depart="741.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg742" type="bg_passenger" depart="742.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg743" type="bg_passenger" depart="743.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg744" type="bg_passenger" depart="744.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg745" type="bg_passenger" depart="745.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg746" type="bg_passenger" depart="746.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg747" type="bg_passenger" depart="747.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg748" type="bg_passenger" depart="748.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="bg749" type="bg_passenger" depart="749.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg750" type="bg_passenger" depart="750.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg751" type="bg_passenger" depart="751.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg752" type="bg_passenger" depart="752.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg753" type="bg_passenger" depart="753.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg754" type="bg_passenger" depart="754.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg755" type="bg_passenger" depart="755.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg756" type="bg_passenger" depart="756.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg757" type="bg_passenger" depart="757.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg758" type="bg_passenger" depart="758.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg759" type="bg_passenger" depart="759.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg760" type="bg_passenger" depart="760.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3B3"/>
    </vehicle>
    <vehicle id="bg761" type="bg_passenger" depart="761.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg762" type="bg_passenger" depart="762.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg763" type="bg_passenger" depart="763.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg764" type="bg_passenger" depart="764.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg765" type="bg_passenger" depart="765.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg766" type="bg_passenger" depart="766.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg767" type="bg_passenger" depart="767.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg768" type="bg_passenger" depart="768.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg769" type="bg_passenger" depart="769.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg770" type="bg_passenger" depart="770.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg771" type="bg_passenger" depart="771.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg772" type="bg_passenger" depart="772.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg773" type="bg_passenger" depart="773.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg774" type="bg_passenger" depart="774.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg775" type="bg_passenger" depart="775.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg776" type="bg_passenger" depart="776.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg777" type="bg_passenger" depart="777.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg778" type="bg_passenger" depart="778.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg779" type="bg_passenger" depart="779.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg780" type="bg_passenger" depart="780.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A1"/>
    </vehicle>
    <vehicle id="bg781" type="bg_passenger" depart="781.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg782" type="bg_passenger" depart="782.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg783" type="bg_passenger" depart="783.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg784" type="bg_passenger" depart="784.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg785" type="bg_passenger" depart="785.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg786" type="bg_passenger" depart="786.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D2 D2D1 D1D0 D0D1"/>
    </vehicle>
    <vehicle id="bg787" type="bg_passenger" depart="787.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg788" type="bg_passenger" depart="788.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B2"/>
    </vehicle>
    <vehicle id="bg789" type="bg_passenger" depart="789.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg790" type="bg_passenger" depart="790.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg791" type="bg_passenger" depart="791.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg792" type="bg_passenger" depart="792.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg793" type="bg_passenger" depart="793.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg794" type="bg_passenger" depart="794.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg795" type="bg_passenger" depart="795.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg796" type="bg_passenger" depart="796.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg797" type="bg_passenger" depart="797.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg798" type="bg_passenger" depart="798.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg799" type="bg_passenger" depart="799.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg800" type="bg_passenger" depart="800.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg801" type="bg_passenger" depart="801.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg802" type="bg_passenger" depart="802.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg803" type="bg_passenger" depart="803.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg804" type="bg_passenger" depart="804.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg805" type="bg_passenger" depart="805.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg806" type="bg_passenger" depart="806.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg807" type="bg_passenger" depart="807.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg808" type="bg_passenger" depart="808.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A1"/>
    </vehicle>
    <vehicle id="bg809" type="bg_passenger" depart="809.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg810" type="bg_passenger" depart="810.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg811" type="bg_passenger" depart="811.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C2"/>
    </vehicle>
    <vehicle id="bg812" type="bg_passenger" depart="812.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg813" type="bg_passenger" depart="813.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg814" type="bg_passenger" depart="814.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg815" type="bg_passenger" depart="815.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg816" type="bg_passenger" depart="816.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg817" type="bg_passenger" depart="817.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg818" type="bg_passenger" depart="818.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg819" type="bg_passenger" depart="819.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg820" type="bg_passenger" depart="820.00" departLane="best" departSpeed="max">
        <route edges="C1C2"/>
    </vehicle>
    <vehicle id="bg821" type="bg_passenger" depart="821.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg822" type="bg_passenger" depart="822.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg823" type="bg_passenger" depart="823.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg824" type="bg_passenger" depart="824.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg825" type="bg_passenger" depart="825.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg826" type="bg_passenger" depart="826.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg827" type="bg_passenger" depart="827.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg828" type="bg_passenger" depart="828.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg829" type="bg_passenger" depart="829.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg830" type="bg_passenger" depart="830.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg831" type="bg_passenger" depart="831.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg832" type="bg_passenger" depart="832.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg833" type="bg_passenger" depart="833.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg834" type="bg_passenger" depart="834.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg835" type="bg_passenger" depart="835.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg836" type="bg_passenger" depart="836.00" departLane="best" departSpeed="max">
        <route edges="C3B3"/>
    </vehicle>
    <vehicle id="bg837" type="bg_passenger" depart="837.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg838" type="bg_passenger" depart="838.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg839" type="bg_passenger" depart="839.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg840" type="bg_passenger" depart="840.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg841" type="bg_passenger" depart="841.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg842" type="bg_passenger" depart="842.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A1 A1A0 A0A1"/>
    </vehicle>
    <vehicle id="bg843" type="bg_passenger" depart="843.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg844" type="bg_passenger" depart="844.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg845" type="bg_passenger" depart="845.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg846" type="bg_passenger" depart="846.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg847" type="bg_passenger" depart="847.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg848" type="bg_passenger" depart="848.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg849" type="bg_passenger" depart="849.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0C0 C0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg850" type="bg_passenger" depart="850.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg851" type="bg_passenger" depart="851.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg852" type="bg_passenger" depart="852.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg853" type="bg_passenger" depart="853.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg854" type="bg_passenger" depart="854.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3A2"/>
    </vehicle>
    <vehicle id="bg855" type="bg_passenger" depart="855.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg856" type="bg_passenger" depart="856.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A2"/>
    </vehicle>
    <vehicle id="bg857" type="bg_passenger" depart="857.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg858" type="bg_passenger" depart="858.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg859" type="bg_passenger" depart="859.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg860" type="bg_passenger" depart="860.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg861" type="bg_passenger" depart="861.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg862" type="bg_passenger" depart="862.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg863" type="bg_passenger" depart="863.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg864" type="bg_passenger" depart="864.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg865" type="bg_passenger" depart="865.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg866" type="bg_passenger" depart="866.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg867" type="bg_passenger" depart="867.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg868" type="bg_passenger" depart="868.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg869" type="bg_passenger" depart="869.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg870" type="bg_passenger" depart="870.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg871" type="bg_passenger" depart="871.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg872" type="bg_passenger" depart="872.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg873" type="bg_passenger" depart="873.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg874" type="bg_passenger" depart="874.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg875" type="bg_passenger" depart="875.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg876" type="bg_passenger" depart="876.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg877" type="bg_passenger" depart="877.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg878" type="bg_passenger" depart="878.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg879" type="bg_passenger" depart="879.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg880" type="bg_passenger" depart="880.00" departLane="best" departSpeed="max">
        <route edges="D2D1"/>
    </vehicle>
    <vehicle id="bg881" type="bg_passenger" depart="881.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg882" type="bg_passenger" depart="882.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg883" type="bg_passenger" depart="883.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B2"/>
    </vehicle>
    <vehicle id="bg884" type="bg_passenger" depart="884.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg885" type="bg_passenger" depart="885.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg886" type="bg_passenger" depart="886.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg887" type="bg_passenger" depart="887.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg888" type="bg_passenger" depart="888.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg889" type="bg_passenger" depart="889.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg890" type="bg_passenger" depart="890.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg891" type="bg_passenger" depart="891.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg892" type="bg_passenger" depart="892.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg893" type="bg_passenger" depart="893.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="bg894" type="bg_passenger" depart="894.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg895" type="bg_passenger" depart="895.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg896" type="bg_passenger" depart="896.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg897" type="bg_passenger" depart="897.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg898" type="bg_passenger" depart="898.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg899" type="bg_passenger" depart="899.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg900" type="bg_passenger" depart="900.00" departLane="best" departSpeed="max">
        <route edges="D1D0"/>
    </vehicle>
    <vehicle id="bg901" type="bg_passenger" depart="901.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg902" type="bg_passenger" depart="902.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg903" type="bg_passenger" depart="903.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg904" type="bg_passenger" depart="904.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg905" type="bg_passenger" depart="905.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg906" type="bg_passenger" depart="906.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg907" type="bg_passenger" depart="907.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg908" type="bg_passenger" depart="908.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg909" type="bg_passenger" depart="909.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg910" type="bg_passenger" depart="910.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg911" type="bg_passenger" depart="911.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg912" type="bg_passenger" depart="912.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg913" type="bg_passenger" depart="913.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg914" type="bg_passenger" depart="914.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg915" type="bg_passenger" depart="915.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg916" type="bg_passenger" depart="916.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg917" type="bg_passenger" depart="917.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg918" type="bg_passenger" depart="918.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3B2"/>
    </vehicle>
    <vehicle id="bg919" type="bg_passenger" depart="919.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg920" type="bg_passenger" depart="920.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg921" type="bg_passenger" depart="921.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg922" type="bg_passenger" depart="922.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg923" type="bg_passenger" depart="923.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg924" type="bg_passenger" depart="924.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg925" type="bg_passenger" depart="925.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1"/>
    </vehicle>
    <vehicle id="bg926" type="bg_passenger" depart="926.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg927" type="bg_passenger" depart="927.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg928" type="bg_passenger" depart="928.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg929" type="bg_passenger" depart="929.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C1"/>
    </vehicle>
    <vehicle id="bg930" type="bg_passenger" depart="930.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg931" type="bg_passenger" depart="931.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg932" type="bg_passenger" depart="932.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg933" type="bg_passenger" depart="933.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg934" type="bg_passenger" depart="934.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3A2 A2A1 A1A2"/>
    </vehicle>
    <vehicle id="bg935" type="bg_passenger" depart="935.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg936" type="bg_passenger" depart="936.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg937" type="bg_passenger" depart="937.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D2"/>
    </vehicle>
    <vehicle id="bg938" type="bg_passenger" depart="938.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg939" type="bg_passenger" depart="939.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg940" type="bg_passenger" depart="940.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg941" type="bg_passenger" depart="941.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg942" type="bg_passenger" depart="942.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg943" type="bg_passenger" depart="943.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg944" type="bg_passenger" depart="944.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg945" type="bg_passenger" depart="945.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg946" type="bg_passenger" depart="946.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bg947" type="bg_passenger" depart="947.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg948" type="bg_passenger" depart="948.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg949" type="bg_passenger" depart="949.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg950" type="bg_passenger" depart="950.00" departLane="best" departSpeed="max">
        <route edges="C1B1"/>
    </vehicle>
    <vehicle id="bg951" type="bg_passenger" depart="951.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1"/>
    </vehicle>
    <vehicle id="bg952" type="bg_passenger" depart="952.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg953" type="bg_passenger" depart="953.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg954" type="bg_passenger" depart="954.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg955" type="bg_passenger" depart="955.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg956" type="bg_passenger" depart="956.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg957" type="bg_passenger" depart="957.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg958" type="bg_passenger" depart="958.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg959" type="bg_passenger" depart="959.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg960" type="bg_passenger" depart="960.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg961" type="bg_passenger" depart="961.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg962" type="bg_passenger" depart="962.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg963" type="bg_passenger" depart="963.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg964" type="bg_passenger" depart="964.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg965" type="bg_passenger" depart="965.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg966" type="bg_passenger" depart="966.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg967" type="bg_passenger" depart="967.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg968" type="bg_passenger" depart="968.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg969" type="bg_passenger" depart="969.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg970" type="bg_passenger" depart="970.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg971" type="bg_passenger" depart="971.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg972" type="bg_passenger" depart="972.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg973" type="bg_passenger" depart="973.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg974" type="bg_passenger" depart="974.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg975" type="bg_passenger" depart="975.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B0 B0B1"/>
    </vehicle>
    <vehicle id="bg976" type="bg_passenger" depart="976.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg977" type="bg_passenger" depart="977.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg978" type="bg_passenger" depart="978.00" departLane="best" departSpeed="max">
        <route edges="D3D2"/>
    </vehicle>
    <vehicle id="bg979" type="bg_passenger" depart="979.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg980" type="bg_passenger" depart="980.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg981" type="bg_passenger" depart="981.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg982" type="bg_passenger" depart="982.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg983" type="bg_passenger" depart="983.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg984" type="bg_passenger" depart="984.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg985" type="bg_passenger" depart="985.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg986" type="bg_passenger" depart="986.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg987" type="bg_passenger" depart="987.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg988" type="bg_passenger" depart="988.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg989" type="bg_passenger" depart="989.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg990" type="bg_passenger" depart="990.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg991" type="bg_passenger" depart="991.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg992" type="bg_passenger" depart="992.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg993" type="bg_passenger" depart="993.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg994" type="bg_passenger" depart="994.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg995" type="bg_passenger" depart="995.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B1"/>
    </vehicle>
    <vehicle id="bg996" type="bg_passenger" depart="996.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg997" type="bg_passenger" depart="997.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg998" type="bg_passenger" depart="998.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg999" type="bg_passenger" depart="999.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1000" type="bg_passenger" depart="1000.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1001" type="bg_passenger" depart="1001.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1002" type="bg_passenger" depart="1002.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1003" type="bg_passenger" depart="1003.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1004" type="bg_passenger" depart="1004.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1005" type="bg_passenger" depart="1005.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1006" type="bg_passenger" depart="1006.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1007" type="bg_passenger" depart="1007.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1008" type="bg_passenger" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1009" type="bg_passenger" depart="1009.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1010" type="bg_passenger" depart="1010.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1011" type="bg_passenger" depart="1011.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1012" type="bg_passenger" depart="1012.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1013" type="bg_passenger" depart="1013.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1014" type="bg_passenger" depart="1014.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1015" type="bg_passenger" depart="1015.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1016" type="bg_passenger" depart="1016.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1017" type="bg_passenger" depart="1017.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1018" type="bg_passenger" depart="1018.00" departLane="best" departSpeed="max">
        <route edges="A1B1"/>
    </vehicle>
    <vehicle id="bg1019" type="bg_passenger" depart="1019.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1020" type="bg_passenger" depart="1020.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1021" type="bg_passenger" depart="1021.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1022" type="bg_passenger" depart="1022.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1023" type="bg_passenger" depart="1023.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1024" type="bg_passenger" depart="1024.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1025" type="bg_passenger" depart="1025.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1026" type="bg_passenger" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1027" type="bg_passenger" depart="1027.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1028" type="bg_passenger" depart="1028.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1029" type="bg_passenger" depart="1029.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1030" type="bg_passenger" depart="1030.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1031" type="bg_passenger" depart="1031.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1032" type="bg_passenger" depart="1032.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1033" type="bg_passenger" depart="1033.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1034" type="bg_passenger" depart="1034.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1035" type="bg_passenger" depart="1035.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1036" type="bg_passenger" depart="1036.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1037" type="bg_passenger" depart="1037.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1038" type="bg_passenger" depart="1038.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1039" type="bg_passenger" depart="1039.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1040" type="bg_passenger" depart="1040.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1041" type="bg_passenger" depart="1041.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1042" type="bg_passenger" depart="1042.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1043" type="bg_passenger" depart="1043.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1044" type="bg_passenger" depart="1044.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1045" type="bg_passenger" depart="1045.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1046" type="bg_passenger" depart="1046.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1047" type="bg_passenger" depart="1047.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1048" type="bg_passenger" depart="1048.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1049" type="bg_passenger" depart="1049.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1050" type="bg_passenger" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1051" type="bg_passenger" depart="1051.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1052" type="bg_passenger" depart="1052.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1053" type="bg_passenger" depart="1053.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1054" type="bg_passenger" depart="1054.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1055" type="bg_passenger" depart="1055.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1056" type="bg_passenger" depart="1056.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1057" type="bg_passenger" depart="1057.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1058" type="bg_passenger" depart="1058.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1059" type="bg_passenger" depart="1059.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1060" type="bg_passenger" depart="1060.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1061" type="bg_passenger" depart="1061.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1062" type="bg_passenger" depart="1062.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1063" type="bg_passenger" depart="1063.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1064" type="bg_passenger" depart="1064.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1065" type="bg_passenger" depart="1065.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1066" type="bg_passenger" depart="1066.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1067" type="bg_passenger" depart="1067.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1068" type="bg_passenger" depart="1068.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1069" type="bg_passenger" depart="1069.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1070" type="bg_passenger" depart="1070.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1071" type="bg_passenger" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1072" type="bg_passenger" depart="1072.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1073" type="bg_passenger" depart="1073.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1074" type="bg_passenger" depart="1074.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1075" type="bg_passenger" depart="1075.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1076" type="bg_passenger" depart="1076.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1077" type="bg_passenger" depart="1077.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1078" type="bg_passenger" depart="1078.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1079" type="bg_passenger" depart="1079.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1080" type="bg_passenger" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1081" type="bg_passenger" depart="1081.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1082" type="bg_passenger" depart="1082.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1083" type="bg_passenger" depart="1083.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1084" type="bg_passenger" depart="1084.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1085" type="bg_passenger" depart="1085.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1086" type="bg_passenger" depart="1086.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1087" type="bg_passenger" depart="1087.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1088" type="bg_passenger" depart="1088.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1089" type="bg_passenger" depart="1089.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1090" type="bg_passenger" depart="1090.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1091" type="bg_passenger" depart="1091.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1092" type="bg_passenger" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1093" type="bg_passenger" depart="1093.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1094" type="bg_passenger" depart="1094.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1095" type="bg_passenger" depart="1095.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1096" type="bg_passenger" depart="1096.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1097" type="bg_passenger" depart="1097.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1098" type="bg_passenger" depart="1098.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1099" type="bg_passenger" depart="1099.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1100" type="bg_passenger" depart="1100.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1101" type="bg_passenger" depart="1101.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1102" type="bg_passenger" depart="1102.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1103" type="bg_passenger" depart="1103.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1104" type="bg_passenger" depart="1104.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2B2 B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1105" type="bg_passenger" depart="1105.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1106" type="bg_passenger" depart="1106.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1107" type="bg_passenger" depart="1107.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1108" type="bg_passenger" depart="1108.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1109" type="bg_passenger" depart="1109.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1110" type="bg_passenger" depart="1110.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1111" type="bg_passenger" depart="1111.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1112" type="bg_passenger" depart="1112.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1113" type="bg_passenger" depart="1113.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1114" type="bg_passenger" depart="1114.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1115" type="bg_passenger" depart="1115.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1116" type="bg_passenger" depart="1116.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1117" type="bg_passenger" depart="1117.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1118" type="bg_passenger" depart="1118.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1119" type="bg_passenger" depart="1119.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1120" type="bg_passenger" depart="1120.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1121" type="bg_passenger" depart="1121.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1122" type="bg_passenger" depart="1122.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1123" type="bg_passenger" depart="1123.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1124" type="bg_passenger" depart="1124.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1125" type="bg_passenger" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1126" type="bg_passenger" depart="1126.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1127" type="bg_passenger" depart="1127.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1128" type="bg_passenger" depart="1128.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1129" type="bg_passenger" depart="1129.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1130" type="bg_passenger" depart="1130.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1131" type="bg_passenger" depart="1131.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1132" type="bg_passenger" depart="1132.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1133" type="bg_passenger" depart="1133.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1134" type="bg_passenger" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1135" type="bg_passenger" depart="1135.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1136" type="bg_passenger" depart="1136.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1137" type="bg_passenger" depart="1137.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1138" type="bg_passenger" depart="1138.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1139" type="bg_passenger" depart="1139.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1140" type="bg_passenger" depart="1140.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1141" type="bg_passenger" depart="1141.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1142" type="bg_passenger" depart="1142.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1143" type="bg_passenger" depart="1143.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1144" type="bg_passenger" depart="1144.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1145" type="bg_passenger" depart="1145.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1146" type="bg_passenger" depart="1146.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3B3 B3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1147" type="bg_passenger" depart="1147.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1148" type="bg_passenger" depart="1148.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1149" type="bg_passenger" depart="1149.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1150" type="bg_passenger" depart="1150.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1151" type="bg_passenger" depart="1151.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1152" type="bg_passenger" depart="1152.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1153" type="bg_passenger" depart="1153.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1154" type="bg_passenger" depart="1154.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1155" type="bg_passenger" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1156" type="bg_passenger" depart="1156.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1157" type="bg_passenger" depart="1157.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1158" type="bg_passenger" depart="1158.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1159" type="bg_passenger" depart="1159.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1160" type="bg_passenger" depart="1160.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1 A1A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1161" type="bg_passenger" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1162" type="bg_passenger" depart="1162.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1163" type="bg_passenger" depart="1163.00" departLane="best" departSpeed="max">
        <route edges="A2B2"/>
    </vehicle>
    <vehicle id="bg1164" type="bg_passenger" depart="1164.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1165" type="bg_passenger" depart="1165.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1166" type="bg_passenger" depart="1166.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1167" type="bg_passenger" depart="1167.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1168" type="bg_passenger" depart="1168.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1169" type="bg_passenger" depart="1169.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1170" type="bg_passenger" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1171" type="bg_passenger" depart="1171.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1172" type="bg_passenger" depart="1172.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1173" type="bg_passenger" depart="1173.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1174" type="bg_passenger" depart="1174.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1175" type="bg_passenger" depart="1175.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1176" type="bg_passenger" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1177" type="bg_passenger" depart="1177.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1178" type="bg_passenger" depart="1178.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1179" type="bg_passenger" depart="1179.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1180" type="bg_passenger" depart="1180.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1181" type="bg_passenger" depart="1181.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1182" type="bg_passenger" depart="1182.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1183" type="bg_passenger" depart="1183.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1184" type="bg_passenger" depart="1184.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1185" type="bg_passenger" depart="1185.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1186" type="bg_passenger" depart="1186.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1187" type="bg_passenger" depart="1187.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1188" type="bg_passenger" depart="1188.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1189" type="bg_passenger" depart="1189.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1190" type="bg_passenger" depart="1190.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1191" type="bg_passenger" depart="1191.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1192" type="bg_passenger" depart="1192.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1193" type="bg_passenger" depart="1193.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1194" type="bg_passenger" depart="1194.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1195" type="bg_passenger" depart="1195.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1196" type="bg_passenger" depart="1196.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1197" type="bg_passenger" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1198" type="bg_passenger" depart="1198.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1199" type="bg_passenger" depart="1199.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1200" type="bg_passenger" depart="1200.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1201" type="bg_passenger" depart="1201.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1202" type="bg_passenger" depart="1202.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1203" type="bg_passenger" depart="1203.00" departLane="best" departSpeed="max">
        <route edges="A2A3"/>
    </vehicle>
    <vehicle id="bg1204" type="bg_passenger" depart="1204.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1205" type="bg_passenger" depart="1205.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1206" type="bg_passenger" depart="1206.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1207" type="bg_passenger" depart="1207.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1208" type="bg_passenger" depart="1208.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1209" type="bg_passenger" depart="1209.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1210" type="bg_passenger" depart="1210.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1211" type="bg_passenger" depart="1211.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1212" type="bg_passenger" depart="1212.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1213" type="bg_passenger" depart="1213.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1214" type="bg_passenger" depart="1214.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1215" type="bg_passenger" depart="1215.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1216" type="bg_passenger" depart="1216.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1217" type="bg_passenger" depart="1217.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1218" type="bg_passenger" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1219" type="bg_passenger" depart="1219.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1220" type="bg_passenger" depart="1220.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1221" type="bg_passenger" depart="1221.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1222" type="bg_passenger" depart="1222.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1223" type="bg_passenger" depart="1223.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1224" type="bg_passenger" depart="1224.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1225" type="bg_passenger" depart="1225.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1226" type="bg_passenger" depart="1226.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1227" type="bg_passenger" depart="1227.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1228" type="bg_passenger" depart="1228.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1229" type="bg_passenger" depart="1229.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1230" type="bg_passenger" depart="1230.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1231" type="bg_passenger" depart="1231.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1232" type="bg_passenger" depart="1232.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1233" type="bg_passenger" depart="1233.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1234" type="bg_passenger" depart="1234.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1235" type="bg_passenger" depart="1235.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1236" type="bg_passenger" depart="1236.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1237" type="bg_passenger" depart="1237.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1238" type="bg_passenger" depart="1238.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1239" type="bg_passenger" depart="1239.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1240" type="bg_passenger" depart="1240.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1241" type="bg_passenger" depart="1241.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1242" type="bg_passenger" depart="1242.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1243" type="bg_passenger" depart="1243.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1244" type="bg_passenger" depart="1244.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1245" type="bg_passenger" depart="1245.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1246" type="bg_passenger" depart="1246.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1247" type="bg_passenger" depart="1247.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1248" type="bg_passenger" depart="1248.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0C0 C0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1249" type="bg_passenger" depart="1249.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1250" type="bg_passenger" depart="1250.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1251" type="bg_passenger" depart="1251.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1252" type="bg_passenger" depart="1252.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1253" type="bg_passenger" depart="1253.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1254" type="bg_passenger" depart="1254.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1255" type="bg_passenger" depart="1255.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1256" type="bg_passenger" depart="1256.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1257" type="bg_passenger" depart="1257.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1258" type="bg_passenger" depart="1258.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1259" type="bg_passenger" depart="1259.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1260" type="bg_passenger" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1261" type="bg_passenger" depart="1261.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1262" type="bg_passenger" depart="1262.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1263" type="bg_passenger" depart="1263.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1264" type="bg_passenger" depart="1264.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1265" type="bg_passenger" depart="1265.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1266" type="bg_passenger" depart="1266.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1267" type="bg_passenger" depart="1267.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1268" type="bg_passenger" depart="1268.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1269" type="bg_passenger" depart="1269.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1270" type="bg_passenger" depart="1270.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1271" type="bg_passenger" depart="1271.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1272" type="bg_passenger" depart="1272.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1273" type="bg_passenger" depart="1273.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1274" type="bg_passenger" depart="1274.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1275" type="bg_passenger" depart="1275.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1276" type="bg_passenger" depart="1276.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1277" type="bg_passenger" depart="1277.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1278" type="bg_passenger" depart="1278.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1279" type="bg_passenger" depart="1279.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1280" type="bg_passenger" depart="1280.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1281" type="bg_passenger" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1282" type="bg_passenger" depart="1282.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1283" type="bg_passenger" depart="1283.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1284" type="bg_passenger" depart="1284.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1285" type="bg_passenger" depart="1285.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1286" type="bg_passenger" depart="1286.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1287" type="bg_passenger" depart="1287.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1288" type="bg_passenger" depart="1288.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1289" type="bg_passenger" depart="1289.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1290" type="bg_passenger" depart="1290.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1291" type="bg_passenger" depart="1291.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1292" type="bg_passenger" depart="1292.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1293" type="bg_passenger" depart="1293.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1294" type="bg_passenger" depart="1294.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1295" type="bg_passenger" depart="1295.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1296" type="bg_passenger" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1297" type="bg_passenger" depart="1297.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1298" type="bg_passenger" depart="1298.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1299" type="bg_passenger" depart="1299.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2A2 A2A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1300" type="bg_passenger" depart="1300.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1301" type="bg_passenger" depart="1301.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1302" type="bg_passenger" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1303" type="bg_passenger" depart="1303.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1304" type="bg_passenger" depart="1304.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1305" type="bg_passenger" depart="1305.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1306" type="bg_passenger" depart="1306.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1307" type="bg_passenger" depart="1307.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1308" type="bg_passenger" depart="1308.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1309" type="bg_passenger" depart="1309.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1310" type="bg_passenger" depart="1310.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1311" type="bg_passenger" depart="1311.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1312" type="bg_passenger" depart="1312.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1313" type="bg_passenger" depart="1313.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1314" type="bg_passenger" depart="1314.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1315" type="bg_passenger" depart="1315.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1316" type="bg_passenger" depart="1316.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1317" type="bg_passenger" depart="1317.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1318" type="bg_passenger" depart="1318.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1319" type="bg_passenger" depart="1319.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1320" type="bg_passenger" depart="1320.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1C2 C2C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1321" type="bg_passenger" depart="1321.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1322" type="bg_passenger" depart="1322.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1323" type="bg_passenger" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1324" type="bg_passenger" depart="1324.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1325" type="bg_passenger" depart="1325.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1326" type="bg_passenger" depart="1326.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1327" type="bg_passenger" depart="1327.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1328" type="bg_passenger" depart="1328.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1329" type="bg_passenger" depart="1329.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1330" type="bg_passenger" depart="1330.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1331" type="bg_passenger" depart="1331.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1332" type="bg_passenger" depart="1332.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1333" type="bg_passenger" depart="1333.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1334" type="bg_passenger" depart="1334.00" departLane="best" departSpeed="max">
        <route edges="C1B1"/>
    </vehicle>
    <vehicle id="bg1335" type="bg_passenger" depart="1335.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1336" type="bg_passenger" depart="1336.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1337" type="bg_passenger" depart="1337.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1338" type="bg_passenger" depart="1338.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1339" type="bg_passenger" depart="1339.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1340" type="bg_passenger" depart="1340.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1341" type="bg_passenger" depart="1341.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1342" type="bg_passenger" depart="1342.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1343" type="bg_passenger" depart="1343.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1344" type="bg_passenger" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1345" type="bg_passenger" depart="1345.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1346" type="bg_passenger" depart="1346.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1347" type="bg_passenger" depart="1347.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1348" type="bg_passenger" depart="1348.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1349" type="bg_passenger" depart="1349.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1350" type="bg_passenger" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1351" type="bg_passenger" depart="1351.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1352" type="bg_passenger" depart="1352.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1353" type="bg_passenger" depart="1353.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1354" type="bg_passenger" depart="1354.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1355" type="bg_passenger" depart="1355.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1356" type="bg_passenger" depart="1356.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1357" type="bg_passenger" depart="1357.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1358" type="bg_passenger" depart="1358.00" departLane="best" departSpeed="max">
        <route edges="C0B0"/>
    </vehicle>
    <vehicle id="bg1359" type="bg_passenger" depart="1359.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1360" type="bg_passenger" depart="1360.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1361" type="bg_passenger" depart="1361.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1362" type="bg_passenger" depart="1362.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1363" type="bg_passenger" depart="1363.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1364" type="bg_passenger" depart="1364.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1365" type="bg_passenger" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1366" type="bg_passenger" depart="1366.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1367" type="bg_passenger" depart="1367.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1368" type="bg_passenger" depart="1368.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1369" type="bg_passenger" depart="1369.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1370" type="bg_passenger" depart="1370.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1371" type="bg_passenger" depart="1371.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1372" type="bg_passenger" depart="1372.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1373" type="bg_passenger" depart="1373.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1374" type="bg_passenger" depart="1374.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1375" type="bg_passenger" depart="1375.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1376" type="bg_passenger" depart="1376.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1377" type="bg_passenger" depart="1377.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1378" type="bg_passenger" depart="1378.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1379" type="bg_passenger" depart="1379.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1380" type="bg_passenger" depart="1380.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1381" type="bg_passenger" depart="1381.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1382" type="bg_passenger" depart="1382.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1383" type="bg_passenger" depart="1383.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1384" type="bg_passenger" depart="1384.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1385" type="bg_passenger" depart="1385.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1386" type="bg_passenger" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1387" type="bg_passenger" depart="1387.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1388" type="bg_passenger" depart="1388.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1389" type="bg_passenger" depart="1389.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1390" type="bg_passenger" depart="1390.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1391" type="bg_passenger" depart="1391.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1392" type="bg_passenger" depart="1392.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1393" type="bg_passenger" depart="1393.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1394" type="bg_passenger" depart="1394.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1395" type="bg_passenger" depart="1395.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1396" type="bg_passenger" depart="1396.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1397" type="bg_passenger" depart="1397.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1398" type="bg_passenger" depart="1398.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1399" type="bg_passenger" depart="1399.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1400" type="bg_passenger" depart="1400.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1401" type="bg_passenger" depart="1401.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1402" type="bg_passenger" depart="1402.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1403" type="bg_passenger" depart="1403.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1404" type="bg_passenger" depart="1404.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1405" type="bg_passenger" depart="1405.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1406" type="bg_passenger" depart="1406.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1407" type="bg_passenger" depart="1407.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1408" type="bg_passenger" depart="1408.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1409" type="bg_passenger" depart="1409.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1410" type="bg_passenger" depart="1410.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1411" type="bg_passenger" depart="1411.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1412" type="bg_passenger" depart="1412.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1413" type="bg_passenger" depart="1413.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1414" type="bg_passenger" depart="1414.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1415" type="bg_passenger" depart="1415.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1416" type="bg_passenger" depart="1416.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1417" type="bg_passenger" depart="1417.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1418" type="bg_passenger" depart="1418.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1419" type="bg_passenger" depart="1419.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1420" type="bg_passenger" depart="1420.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1421" type="bg_passenger" depart="1421.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1422" type="bg_passenger" depart="1422.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1423" type="bg_passenger" depart="1423.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1424" type="bg_passenger" depart="1424.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1425" type="bg_passenger" depart="1425.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1426" type="bg_passenger" depart="1426.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1427" type="bg_passenger" depart="1427.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1428" type="bg_passenger" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1429" type="bg_passenger" depart="1429.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1430" type="bg_passenger" depart="1430.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1C2 C2C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1431" type="bg_passenger" depart="1431.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1432" type="bg_passenger" depart="1432.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1433" type="bg_passenger" depart="1433.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1434" type="bg_passenger" depart="1434.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1435" type="bg_passenger" depart="1435.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1436" type="bg_passenger" depart="1436.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1437" type="bg_passenger" depart="1437.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1438" type="bg_passenger" depart="1438.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1439" type="bg_passenger" depart="1439.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1440" type="bg_passenger" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1441" type="bg_passenger" depart="1441.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1442" type="bg_passenger" depart="1442.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1443" type="bg_passenger" depart="1443.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1444" type="bg_passenger" depart="1444.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1445" type="bg_passenger" depart="1445.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1446" type="bg_passenger" depart="1446.00" departLane="best" departSpeed="max">
        <route edges="B2B1"/>
    </vehicle>
    <vehicle id="bg1447" type="bg_passenger" depart="1447.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1448" type="bg_passenger" depart="1448.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1449" type="bg_passenger" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1450" type="bg_passenger" depart="1450.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1451" type="bg_passenger" depart="1451.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1452" type="bg_passenger" depart="1452.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1453" type="bg_passenger" depart="1453.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1454" type="bg_passenger" depart="1454.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1455" type="bg_passenger" depart="1455.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1456" type="bg_passenger" depart="1456.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1457" type="bg_passenger" depart="1457.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1458" type="bg_passenger" depart="1458.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1459" type="bg_passenger" depart="1459.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1460" type="bg_passenger" depart="1460.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1461" type="bg_passenger" depart="1461.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1462" type="bg_passenger" depart="1462.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1463" type="bg_passenger" depart="1463.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1464" type="bg_passenger" depart="1464.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1465" type="bg_passenger" depart="1465.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1466" type="bg_passenger" depart="1466.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0C0 C0D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1467" type="bg_passenger" depart="1467.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1468" type="bg_passenger" depart="1468.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0D1 D1D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1469" type="bg_passenger" depart="1469.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1470" type="bg_passenger" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1471" type="bg_passenger" depart="1471.00" departLane="best" departSpeed="max">
        <route edges="A1B1"/>
    </vehicle>
    <vehicle id="bg1472" type="bg_passenger" depart="1472.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1473" type="bg_passenger" depart="1473.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1474" type="bg_passenger" depart="1474.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1475" type="bg_passenger" depart="1475.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1476" type="bg_passenger" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1477" type="bg_passenger" depart="1477.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1478" type="bg_passenger" depart="1478.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1479" type="bg_passenger" depart="1479.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1480" type="bg_passenger" depart="1480.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1481" type="bg_passenger" depart="1481.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1482" type="bg_passenger" depart="1482.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1483" type="bg_passenger" depart="1483.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1484" type="bg_passenger" depart="1484.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1485" type="bg_passenger" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1486" type="bg_passenger" depart="1486.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1487" type="bg_passenger" depart="1487.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1488" type="bg_passenger" depart="1488.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1489" type="bg_passenger" depart="1489.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1490" type="bg_passenger" depart="1490.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1491" type="bg_passenger" depart="1491.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1492" type="bg_passenger" depart="1492.00" departLane="best" departSpeed="max">
        <route edges="A3B3"/>
    </vehicle>
    <vehicle id="bg1493" type="bg_passenger" depart="1493.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1494" type="bg_passenger" depart="1494.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1495" type="bg_passenger" depart="1495.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1496" type="bg_passenger" depart="1496.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1497" type="bg_passenger" depart="1497.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1498" type="bg_passenger" depart="1498.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1499" type="bg_passenger" depart="1499.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1500" type="bg_passenger" depart="1500.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1501" type="bg_passenger" depart="1501.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1502" type="bg_passenger" depart="1502.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1503" type="bg_passenger" depart="1503.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1504" type="bg_passenger" depart="1504.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1505" type="bg_passenger" depart="1505.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1506" type="bg_passenger" depart="1506.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1507" type="bg_passenger" depart="1507.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1508" type="bg_passenger" depart="1508.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1509" type="bg_passenger" depart="1509.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1510" type="bg_passenger" depart="1510.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1511" type="bg_passenger" depart="1511.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1512" type="bg_passenger" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1513" type="bg_passenger" depart="1513.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1514" type="bg_passenger" depart="1514.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1515" type="bg_passenger" depart="1515.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1516" type="bg_passenger" depart="1516.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1517" type="bg_passenger" depart="1517.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1518" type="bg_passenger" depart="1518.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1519" type="bg_passenger" depart="1519.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1520" type="bg_passenger" depart="1520.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1521" type="bg_passenger" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1522" type="bg_passenger" depart="1522.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1523" type="bg_passenger" depart="1523.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1524" type="bg_passenger" depart="1524.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1525" type="bg_passenger" depart="1525.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1526" type="bg_passenger" depart="1526.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1527" type="bg_passenger" depart="1527.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1528" type="bg_passenger" depart="1528.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1529" type="bg_passenger" depart="1529.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1530" type="bg_passenger" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1531" type="bg_passenger" depart="1531.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1532" type="bg_passenger" depart="1532.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1533" type="bg_passenger" depart="1533.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="bg1534" type="bg_passenger" depart="1534.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1535" type="bg_passenger" depart="1535.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1536" type="bg_passenger" depart="1536.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1537" type="bg_passenger" depart="1537.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1538" type="bg_passenger" depart="1538.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1539" type="bg_passenger" depart="1539.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1540" type="bg_passenger" depart="1540.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1541" type="bg_passenger" depart="1541.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1542" type="bg_passenger" depart="1542.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1543" type="bg_passenger" depart="1543.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1544" type="bg_passenger" depart="1544.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="bg1545" type="bg_passenger" depart="1545.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1546" type="bg_passenger" depart="1546.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1547" type="bg_passenger" depart="1547.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1548" type="bg_passenger" depart="1548.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1549" type="bg_passenger" depart="1549.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1550" type="bg_passenger" depart="1550.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1551" type="bg_passenger" depart="1551.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1552" type="bg_passenger" depart="1552.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1553" type="bg_passenger" depart="1553.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1554" type="bg_passenger" depart="1554.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3A2 A2A1 A1A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1555" type="bg_passenger" depart="1555.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1556" type="bg_passenger" depart="1556.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1557" type="bg_passenger" depart="1557.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1558" type="bg_passenger" depart="1558.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1559" type="bg_passenger" depart="1559.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1560" type="bg_passenger" depart="1560.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1561" type="bg_passenger" depart="1561.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1562" type="bg_passenger" depart="1562.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1563" type="bg_passenger" depart="1563.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1564" type="bg_passenger" depart="1564.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1565" type="bg_passenger" depart="1565.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1566" type="bg_passenger" depart="1566.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1567" type="bg_passenger" depart="1567.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1568" type="bg_passenger" depart="1568.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1569" type="bg_passenger" depart="1569.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3B3 B3A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1570" type="bg_passenger" depart="1570.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1571" type="bg_passenger" depart="1571.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1572" type="bg_passenger" depart="1572.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1573" type="bg_passenger" depart="1573.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1574" type="bg_passenger" depart="1574.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1575" type="bg_passenger" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1576" type="bg_passenger" depart="1576.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1577" type="bg_passenger" depart="1577.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1578" type="bg_passenger" depart="1578.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1579" type="bg_passenger" depart="1579.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1580" type="bg_passenger" depart="1580.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1581" type="bg_passenger" depart="1581.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1582" type="bg_passenger" depart="1582.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1583" type="bg_passenger" depart="1583.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1584" type="bg_passenger" depart="1584.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1585" type="bg_passenger" depart="1585.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1586" type="bg_passenger" depart="1586.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1587" type="bg_passenger" depart="1587.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1588" type="bg_passenger" depart="1588.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg1589" type="bg_passenger" depart="1589.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1"/>
    </vehicle>
    <vehicle id="bg1590" type="bg_passenger" depart="1590.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1591" type="bg_passenger" depart="1591.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1592" type="bg_passenger" depart="1592.00" departLane="best" departSpeed="max">
        <route edges="A0A1"/>
    </vehicle>
    <vehicle id="bg1593" type="bg_passenger" depart="1593.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1594" type="bg_passenger" depart="1594.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1595" type="bg_passenger" depart="1595.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1596" type="bg_passenger" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1597" type="bg_passenger" depart="1597.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1598" type="bg_passenger" depart="1598.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1599" type="bg_passenger" depart="1599.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1600" type="bg_passenger" depart="1600.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1601" type="bg_passenger" depart="1601.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1602" type="bg_passenger" depart="1602.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1603" type="bg_passenger" depart="1603.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1604" type="bg_passenger" depart="1604.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1605" type="bg_passenger" depart="1605.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1606" type="bg_passenger" depart="1606.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1607" type="bg_passenger" depart="1607.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1608" type="bg_passenger" depart="1608.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1609" type="bg_passenger" depart="1609.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1610" type="bg_passenger" depart="1610.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1611" type="bg_passenger" depart="1611.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1612" type="bg_passenger" depart="1612.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1613" type="bg_passenger" depart="1613.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1614" type="bg_passenger" depart="1614.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1615" type="bg_passenger" depart="1615.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1616" type="bg_passenger" depart="1616.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1617" type="bg_passenger" depart="1617.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1618" type="bg_passenger" depart="1618.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1619" type="bg_passenger" depart="1619.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1620" type="bg_passenger" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1621" type="bg_passenger" depart="1621.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1622" type="bg_passenger" depart="1622.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3C3 C3B3 B3A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1623" type="bg_passenger" depart="1623.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1624" type="bg_passenger" depart="1624.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1625" type="bg_passenger" depart="1625.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C2 C2C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1626" type="bg_passenger" depart="1626.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1627" type="bg_passenger" depart="1627.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1628" type="bg_passenger" depart="1628.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1629" type="bg_passenger" depart="1629.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3B3 B3A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1630" type="bg_passenger" depart="1630.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1631" type="bg_passenger" depart="1631.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1632" type="bg_passenger" depart="1632.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1633" type="bg_passenger" depart="1633.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1634" type="bg_passenger" depart="1634.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1635" type="bg_passenger" depart="1635.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1636" type="bg_passenger" depart="1636.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1637" type="bg_passenger" depart="1637.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1638" type="bg_passenger" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1639" type="bg_passenger" depart="1639.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1640" type="bg_passenger" depart="1640.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1641" type="bg_passenger" depart="1641.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1642" type="bg_passenger" depart="1642.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1643" type="bg_passenger" depart="1643.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1644" type="bg_passenger" depart="1644.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1645" type="bg_passenger" depart="1645.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1646" type="bg_passenger" depart="1646.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1647" type="bg_passenger" depart="1647.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1648" type="bg_passenger" depart="1648.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg1649" type="bg_passenger" depart="1649.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1650" type="bg_passenger" depart="1650.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1651" type="bg_passenger" depart="1651.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1652" type="bg_passenger" depart="1652.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1653" type="bg_passenger" depart="1653.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1654" type="bg_passenger" depart="1654.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1655" type="bg_passenger" depart="1655.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1656" type="bg_passenger" depart="1656.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1657" type="bg_passenger" depart="1657.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3B3 B3A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1658" type="bg_passenger" depart="1658.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1659" type="bg_passenger" depart="1659.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1660" type="bg_passenger" depart="1660.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1661" type="bg_passenger" depart="1661.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1662" type="bg_passenger" depart="1662.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1663" type="bg_passenger" depart="1663.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1664" type="bg_passenger" depart="1664.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1665" type="bg_passenger" depart="1665.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1666" type="bg_passenger" depart="1666.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="bg1667" type="bg_passenger" depart="1667.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1668" type="bg_passenger" depart="1668.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1669" type="bg_passenger" depart="1669.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1670" type="bg_passenger" depart="1670.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1671" type="bg_passenger" depart="1671.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1672" type="bg_passenger" depart="1672.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg1673" type="bg_passenger" depart="1673.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1674" type="bg_passenger" depart="1674.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1675" type="bg_passenger" depart="1675.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1676" type="bg_passenger" depart="1676.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1677" type="bg_passenger" depart="1677.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1678" type="bg_passenger" depart="1678.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1679" type="bg_passenger" depart="1679.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1680" type="bg_passenger" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1681" type="bg_passenger" depart="1681.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1682" type="bg_passenger" depart="1682.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1683" type="bg_passenger" depart="1683.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1684" type="bg_passenger" depart="1684.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1685" type="bg_passenger" depart="1685.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1686" type="bg_passenger" depart="1686.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1687" type="bg_passenger" depart="1687.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1688" type="bg_passenger" depart="1688.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1 B1B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1689" type="bg_passenger" depart="1689.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1690" type="bg_passenger" depart="1690.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1691" type="bg_passenger" depart="1691.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1692" type="bg_passenger" depart="1692.00" departLane="best" departSpeed="max">
        <route edges="B3C3"/>
    </vehicle>
    <vehicle id="bg1693" type="bg_passenger" depart="1693.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1694" type="bg_passenger" depart="1694.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1695" type="bg_passenger" depart="1695.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1696" type="bg_passenger" depart="1696.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1697" type="bg_passenger" depart="1697.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1698" type="bg_passenger" depart="1698.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1699" type="bg_passenger" depart="1699.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1700" type="bg_passenger" depart="1700.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1701" type="bg_passenger" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1702" type="bg_passenger" depart="1702.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1703" type="bg_passenger" depart="1703.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1704" type="bg_passenger" depart="1704.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1705" type="bg_passenger" depart="1705.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1706" type="bg_passenger" depart="1706.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1707" type="bg_passenger" depart="1707.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1708" type="bg_passenger" depart="1708.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1709" type="bg_passenger" depart="1709.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1710" type="bg_passenger" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1711" type="bg_passenger" depart="1711.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0D1"/>
    </vehicle>
    <vehicle id="bg1712" type="bg_passenger" depart="1712.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1713" type="bg_passenger" depart="1713.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1714" type="bg_passenger" depart="1714.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1715" type="bg_passenger" depart="1715.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1716" type="bg_passenger" depart="1716.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1717" type="bg_passenger" depart="1717.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1718" type="bg_passenger" depart="1718.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1719" type="bg_passenger" depart="1719.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1720" type="bg_passenger" depart="1720.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1721" type="bg_passenger" depart="1721.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1722" type="bg_passenger" depart="1722.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg1723" type="bg_passenger" depart="1723.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1724" type="bg_passenger" depart="1724.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1725" type="bg_passenger" depart="1725.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1726" type="bg_passenger" depart="1726.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1727" type="bg_passenger" depart="1727.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1728" type="bg_passenger" depart="1728.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1729" type="bg_passenger" depart="1729.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1C1 C1B1 B1A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1730" type="bg_passenger" depart="1730.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C2"/>
    </vehicle>
    <vehicle id="bg1731" type="bg_passenger" depart="1731.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1732" type="bg_passenger" depart="1732.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1733" type="bg_passenger" depart="1733.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1734" type="bg_passenger" depart="1734.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1735" type="bg_passenger" depart="1735.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1736" type="bg_passenger" depart="1736.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg1737" type="bg_passenger" depart="1737.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg1738" type="bg_passenger" depart="1738.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg1739" type="bg_passenger" depart="1739.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1740" type="bg_passenger" depart="1740.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1741" type="bg_passenger" depart="1741.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1742" type="bg_passenger" depart="1742.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg1743" type="bg_passenger" depart="1743.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1744" type="bg_passenger" depart="1744.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1745" type="bg_passenger" depart="1745.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1746" type="bg_passenger" depart="1746.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg1747" type="bg_passenger" depart="1747.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg1748" type="bg_passenger" depart="1748.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1749" type="bg_passenger" depart="1749.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg1750" type="bg_passenger" depart="1750.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="bg1751" type="bg_passenger" depart="1751.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1752" type="bg_passenger" depart="1752.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1753" type="bg_passenger" depart="1753.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1754" type="bg_passenger" depart="1754.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D0"/>
    </vehicle>
    <vehicle id="bg1755" type="bg_passenger" depart="1755.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1756" type="bg_passenger" depart="1756.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg1757" type="bg_passenger" depart="1757.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3B3"/>
    </vehicle>
    <vehicle id="bg1758" type="bg_passenger" depart="1758.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1759" type="bg_passenger" depart="1759.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1760" type="bg_passenger" depart="1760.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg1761" type="bg_passenger" depart="1761.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1762" type="bg_passenger" depart="1762.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1763" type="bg_passenger" depart="1763.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg1764" type="bg_passenger" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="C2D2"/>
    </vehicle>
    <vehicle id="bg1765" type="bg_passenger" depart="1765.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg1766" type="bg_passenger" depart="1766.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg1767" type="bg_passenger" depart="1767.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg1768" type="bg_passenger" depart="1768.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg1769" type="bg_passenger" depart="1769.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1770" type="bg_passenger" depart="1770.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg1771" type="bg_passenger" depart="1771.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg1772" type="bg_passenger" depart="1772.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg1773" type="bg_passenger" depart="1773.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg1774" type="bg_passenger" depart="1774.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1775" type="bg_passenger" depart="1775.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg1776" type="bg_passenger" depart="1776.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1C1"/>
    </vehicle>
    <vehicle id="bg1777" type="bg_passenger" depart="1777.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg1778" type="bg_passenger" depart="1778.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1779" type="bg_passenger" depart="1779.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1780" type="bg_passenger" depart="1780.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1781" type="bg_passenger" depart="1781.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0D0"/>
    </vehicle>
    <vehicle id="bg1782" type="bg_passenger" depart="1782.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1783" type="bg_passenger" depart="1783.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg1784" type="bg_passenger" depart="1784.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1785" type="bg_passenger" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1786" type="bg_passenger" depart="1786.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg1787" type="bg_passenger" depart="1787.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1788" type="bg_passenger" depart="1788.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg1789" type="bg_passenger" depart="1789.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg1790" type="bg_passenger" depart="1790.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2B2"/>
    </vehicle>
    <vehicle id="bg1791" type="bg_passenger" depart="1791.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg1792" type="bg_passenger" depart="1792.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg1793" type="bg_passenger" depart="1793.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg1794" type="bg_passenger" depart="1794.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg1795" type="bg_passenger" depart="1795.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg1796" type="bg_passenger" depart="1796.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg1797" type="bg_passenger" depart="1797.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg1798" type="bg_passenger" depart="1798.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg1799" type="bg_passenger" depart="1799.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
</routes>
