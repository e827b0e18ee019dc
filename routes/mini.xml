<?xml version='1.0' encoding='UTF-8'?>
<routes>
   <route id="0" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="111.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="111.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="21.500" yaw="-90.000" z="0.0" />
      <weather id="SoftRainDawn" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="225.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="158.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="158.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="52.500" yaw="90.000" z="0.0" />
      <weather id="SoftRainNight" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="135.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="2" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="315.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.000" y="221.750" yaw="180.000" z="0.0" />
      <weather id="CloudyNoon" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="135.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="3" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="311.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="386.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="461.250" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="386.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="319.250" yaw="-90.000" z="0.0" />
      <weather id="MidRainNoon" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="4" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="222.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="422.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="25.000" y="441.750" yaw="180.000" z="0.0" />
      <weather id="WetCloudyNoon" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="135.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="5" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="1188.750" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="819.250" y="201.750" yaw="180.000" z="0.0" />
      <weather id="HardRainNight" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="0.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
</routes>