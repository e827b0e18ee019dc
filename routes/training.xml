<?xml version='1.0' encoding='UTF-8'?>
<routes>
   <route id="1000" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="186.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="96.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="87.500" y="98.250" yaw="0.000" z="0.0" />
      <weather id="SoftRainMorning" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1001" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="198.500" y="-1.750" yaw="0.000" z="0.0" />
      <weather id="SoftRainNight" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1002" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="111.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="111.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="87.500" y="98.250" yaw="0.000" z="0.0" />
      <weather id="SoftRainNoon" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1003" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="221.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="221.750" y="185.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="96.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="186.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="242.500" y="201.750" yaw="180.000" z="0.0" />
      <weather id="SoftRainMorning" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1004" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.250" y="185.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.250" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="186.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="131.500" y="201.750" yaw="180.000" z="0.0" />
      <weather id="SoftRainMorning" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1005" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="186.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="96.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="197.500" y="198.250" yaw="0.000" z="0.0" />
      <weather id="WetCloudyNight" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1006" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="221.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="221.750" y="185.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="308.500" y="198.250" yaw="0.000" z="0.0" />
      <weather id="WetCloudyDawn" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1007" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="221.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="221.750" y="185.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="96.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="178.500" yaw="90.000" z="0.0" />
      <weather id="SoftRainMorning" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1008" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="308.500" y="-1.750" yaw="0.000" z="0.0" />
      <weather id="SoftRainSunset" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1009" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="221.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="221.750" y="177.500" yaw="90.000" z="0.0" />
      <weather id="SoftRainDawn" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1010" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="111.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="111.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="178.500" yaw="90.000" z="0.0" />
      <weather id="WetCloudyMorning" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1011" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="96.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="111.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="111.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="197.500" y="98.250" yaw="0.000" z="0.0" />
      <weather id="HardRainNoon" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1012" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="242.500" y="101.750" yaw="180.000" z="0.0" />
      <weather id="SoftRainDawn" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1013" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="96.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="198.500" y="-1.750" yaw="0.000" z="0.0" />
      <weather id="HardRainMorning" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1014" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="186.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.250" y="185.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.250" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.500" y="1.750" yaw="180.000" z="0.0" />
      <weather id="WetCloudyNoon" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1015" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="218.250" y="185.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.250" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="186.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="96.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="242.500" y="101.750" yaw="180.000" z="0.0" />
      <weather id="WetNoon" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1016" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="21.500" y="1.750" yaw="180.000" z="0.0" />
      <weather id="WetSunset" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1017" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="221.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="221.750" y="185.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="308.500" y="198.250" yaw="0.000" z="0.0" />
      <weather id="CloudySunset" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1018" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="96.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="21.500" y="1.750" yaw="180.000" z="0.0" />
      <weather id="CloudyTwilight" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1019" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="186.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="96.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.250" y="185.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.250" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="186.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="131.500" y="201.750" yaw="180.000" z="0.0" />
      <weather id="WetCloudyDawn" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1020" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="22.500" yaw="-90.000" z="0.0" />
      <weather id="WetMorning" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1021" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="186.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.250" y="185.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.250" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="307.500" y="98.250" yaw="0.000" z="0.0" />
      <weather id="HardRainMorning" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1022" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="206.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="233.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="85.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="331.750" y="186.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="96.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="21.500" yaw="-90.000" z="0.0" />
      <weather id="WetNight" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1023" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="114.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="186.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="96.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="316.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.250" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="315.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="234.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="101.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="111.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="111.750" y="77.500" yaw="90.000" z="0.0" />
      <weather id="WetMorning" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1024" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="135.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="161.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="161.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.500" y="76.750" yaw="180.000" z="0.0" />
      <weather id="MidRainDawn" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1025" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="161.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="161.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="135.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="97.500" yaw="-90.000" z="0.0" />
      <weather id="MidRainNoon" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1026" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="-1.750" yaw="0.000" z="0.0" />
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
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.500" y="148.250" yaw="0.000" z="0.0" />
      <weather id="CloudyNight" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1027" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="135.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.500" y="76.750" yaw="180.000" z="0.0" />
      <weather id="WetSunset" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1028" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="135.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.500" y="148.250" yaw="0.000" z="0.0" />
      <weather id="SoftRainMorning" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1029" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="52.500" yaw="90.000" z="0.0" />
      <weather id="MidRainDawn" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1030" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="135.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="97.500" yaw="-90.000" z="0.0" />
      <weather id="WetNight" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1031" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="161.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="161.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="101.500" y="1.750" yaw="180.000" z="0.0" />
      <weather id="SoftRainNoon" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1032" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="135.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="97.500" yaw="-90.000" z="0.0" />
      <weather id="WetSunset" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1033" town="Town02">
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
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="217.500" y="73.250" yaw="0.000" z="0.0" />
      <weather id="MidRainNight" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1034" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="158.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="158.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="21.500" yaw="-90.000" z="0.0" />
      <weather id="SoftRainTwilight" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1035" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="97.500" yaw="-90.000" z="0.0" />
      <weather id="SoftRainSunset" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1036" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="161.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="161.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="135.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="21.500" yaw="-90.000" z="0.0" />
      <weather id="WetCloudyNight" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1037" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="52.500" yaw="90.000" z="0.0" />
      <weather id="WetTwilight" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1038" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="135.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="21.500" yaw="-90.000" z="0.0" />
      <weather id="WetCloudyNoon" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1039" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="158.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="158.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="22.500" y="76.750" yaw="180.000" z="0.0" />
      <weather id="HardRainSunset" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1040" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.500" y="-1.750" yaw="0.000" z="0.0" />
      <weather id="CloudySunset" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1041" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="135.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.500" y="148.250" yaw="0.000" z="0.0" />
      <weather id="HardRainTwilight" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1042" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="135.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="135.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="21.500" y="151.750" yaw="180.000" z="0.0" />
      <weather id="SoftRainDawn" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1043" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="135.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="158.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="158.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="21.500" y="1.750" yaw="180.000" z="0.0" />
      <weather id="MidRainNoon" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1044" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="161.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="161.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="135.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="97.500" yaw="-90.000" z="0.0" />
      <weather id="HardRainSunset" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1045" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="135.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="217.500" y="73.250" yaw="0.000" z="0.0" />
      <weather id="WetCloudyTwilight" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1046" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="151.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="135.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="78.250" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="137.500" y="-1.750" yaw="0.000" z="0.0" />
      <weather id="WetCloudyMorning" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1047" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="76.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="81.750" y="135.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="173.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="136.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="89.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="65.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="73.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="158.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="158.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="218.500" y="-1.750" yaw="0.000" z="0.0" />
      <weather id="WetCloudyMorning" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1048" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="205.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="234.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="315.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="118.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="118.250" y="238.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="118.250" y="202.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="114.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="114.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="118.250" y="18.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="217.500" y="-1.750" yaw="0.000" z="0.0" />
      <weather id="WetTwilight" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1049" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="205.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="188.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="93.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="205.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="22.500" y="221.750" yaw="180.000" z="0.0" />
      <weather id="HardRainSunset" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1050" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="188.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="392.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="233.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="316.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="118.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="118.250" y="238.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="234.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="315.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="315.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="252.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="108.250" yaw="0.000" z="0.0" />
      <weather id="WetCloudyNight" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1051" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="315.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="114.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="118.250" y="18.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="93.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="205.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="238.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="21.500" y="331.750" yaw="180.000" z="0.0" />
      <weather id="HardRainDawn" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1052" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="202.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="238.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="316.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="22.500" yaw="-90.000" z="0.0" />
      <weather id="WetCloudyDawn" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1053" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="328.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="93.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="188.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="252.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="315.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="316.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="233.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="392.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="392.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="458.500" y="218.250" yaw="0.000" z="0.0" />
      <weather id="HardRainMorning" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1054" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="93.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="18.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="205.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.000" y="218.250" yaw="0.000" z="0.0" />
      <weather id="SoftRainNoon" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1055" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="222.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="205.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="188.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="93.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="18.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="84.000" yaw="90.000" z="0.0" />
      <weather id="CloudyDawn" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1056" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="392.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="233.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="316.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="315.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="252.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="252.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="315.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="315.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="238.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="217.500" y="328.250" yaw="0.000" z="0.0" />
      <weather id="WetNoon" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1057" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="188.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="252.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="315.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="315.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="234.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="316.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="114.750" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="114.750" y="246.000" yaw="-90.000" z="0.0" />
      <weather id="WetCloudyMorning" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1058" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="93.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="188.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="252.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="315.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="316.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="233.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="392.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="188.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="266.000" y="115.250" yaw="180.000" z="0.0" />
      <weather id="SoftRainNoon" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1059" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="222.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="188.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="252.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="315.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="316.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="233.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="392.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="205.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="234.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="316.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.000" y="328.250" yaw="0.000" z="0.0" />
      <weather id="HardRainNoon" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1060" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="188.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="188.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="93.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="386.000" y="111.750" yaw="180.000" z="0.0" />
      <weather id="MidRainDawn" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1061" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="205.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="234.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="316.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="315.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="252.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="392.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="233.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="316.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="146.000" y="331.750" yaw="180.000" z="0.0" />
      <weather id="MidRainMorning" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1062" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="93.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="188.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="392.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="233.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="316.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="315.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="252.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="252.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="315.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="315.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="320.000" y="218.250" yaw="0.000" z="0.0" />
      <weather id="WetNoon" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1063" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="315.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="188.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="222.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="118.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="114.750" y="18.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="222.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="93.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="18.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="202.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="217.500" y="218.250" yaw="0.000" z="0.0" />
      <weather id="CloudyNoon" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1064" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="202.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="238.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="316.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="222.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="21.500" yaw="-90.000" z="0.0" />
      <weather id="WetMorning" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1065" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="118.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="114.750" y="18.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="202.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="238.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="316.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="18.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="222.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="180.000" yaw="90.000" z="0.0" />
      <weather id="SoftRainSunset" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1066" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="93.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="18.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="361.750" y="180.000" yaw="90.000" z="0.0" />
      <weather id="WetSunset" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1067" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="392.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="233.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="316.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="118.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="114.750" y="238.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="234.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="316.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="315.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="93.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="205.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="320.000" y="218.250" yaw="0.000" z="0.0" />
      <weather id="SoftRainMorning" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1068" town="Town03">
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
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="188.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="93.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="197.500" yaw="90.000" z="0.0" />
      <weather id="HardRainDawn" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1069" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="316.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="14.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="205.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="328.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="204.000" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="208.686" yaw="45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="376.000" y="220.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="371.314" y="231.314" yaw="135.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="360.000" y="236.000" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="188.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="93.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="478.250" y="21.500" yaw="-90.000" z="0.0" />
      <weather id="SoftRainTwilight" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1070" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="118.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="114.750" y="238.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="221.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="202.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="238.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="316.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="114.750" y="202.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="114.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="205.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="234.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="316.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="94.000" y="328.250" yaw="0.000" z="0.0" />
      <weather id="WetNight" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1071" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="205.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="222.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="14.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="374.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="466.500" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="481.750" y="93.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="463.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="378.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="222.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="202.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="125.250" y="238.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="121.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="316.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="234.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="218.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="234.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="241.750" y="315.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="315.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="252.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="231.314" yaw="225.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="344.000" y="220.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="348.686" y="208.686" yaw="-45.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="188.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.250" y="136.000" yaw="-90.000" z="0.0" />
      <weather id="MidRainNight" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1072" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="-5.625" y="563.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-9.375" y="334.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-9.375" y="266.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="-5.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="-5.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="855.000" y="-5.625" yaw="0.000" z="0.0" />
      <weather id="SoftRainMorning" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1073" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="188.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="34.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.875" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="266.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="334.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="563.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="590.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="408.000" y="590.625" yaw="0.000" z="0.0" />
      <weather id="HardRainMorning" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1074" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="213.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="288.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="311.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="386.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="461.250" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="386.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="311.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="311.250" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="435.500" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="314.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="388.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="461.250" y="398.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="398.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="386.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="311.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="588.750" y="301.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="464.500" y="301.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="435.500" y="301.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="311.250" y="301.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="311.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="386.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="398.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="398.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="388.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="314.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="464.500" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="588.750" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="288.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="213.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="469.250" y="201.750" yaw="180.000" z="0.0" />
      <weather id="WetNoon" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1075" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="213.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="288.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="311.250" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="435.500" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="464.500" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="588.750" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="288.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="213.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="461.250" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="211.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="285.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="435.500" y="301.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="311.250" y="301.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="288.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="213.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="188.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="34.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="909.375" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="905.625" y="266.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="905.625" y="334.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="905.625" y="555.000" yaw="90.000" z="0.0" />
      <weather id="HardRainDawn" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1076" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="314.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="388.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="461.250" y="398.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="398.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="386.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="311.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="588.750" y="301.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="464.500" y="301.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="435.500" y="301.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="311.250" y="301.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="288.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="213.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="188.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="34.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="855.000" y="-1.875" yaw="0.000" z="0.0" />
      <weather id="WetCloudyTwilight" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1077" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="288.750" y="301.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="301.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="334.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="563.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="594.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="590.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="566.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="411.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="461.250" y="398.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="398.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="386.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="311.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="611.250" y="298.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="858.000" y="298.125" yaw="0.000" z="0.0" />
      <weather id="CloudyMorning" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1078" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="594.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="590.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="890.625" y="563.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="894.375" y="334.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="894.375" y="266.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="890.625" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="258.000" yaw="90.000" z="0.0" />
      <weather id="CloudyMorning" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1079" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="311.250" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="435.500" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="464.500" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="588.750" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="611.250" y="298.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="866.000" y="298.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="901.875" y="334.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="909.375" y="563.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="609.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="609.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="609.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="601.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="563.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="334.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="298.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="280.750" y="298.125" yaw="0.000" z="0.0" />
      <weather id="MidRainTwilight" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1080" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="334.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.875" y="563.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="598.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="594.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="594.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="594.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="894.375" y="563.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="894.375" y="342.000" yaw="-90.000" z="0.0" />
      <weather id="HardRainNoon" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1081" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="386.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="311.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="611.250" y="298.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="866.000" y="298.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="890.625" y="266.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="890.625" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="258.000" yaw="90.000" z="0.0" />
      <weather id="WetCloudyDawn" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1082" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="266.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="334.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="563.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="590.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="590.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="566.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="411.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="386.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="311.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="288.750" y="301.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="301.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="266.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="45.000" yaw="-90.000" z="0.0" />
      <weather id="MidRainMorning" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1083" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="314.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="388.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="386.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="311.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="288.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="213.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="211.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="285.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="435.500" y="301.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="311.250" y="301.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="311.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="386.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="398.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="398.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="388.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="314.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="464.500" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="588.750" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="311.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="386.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="461.250" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.875" y="411.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.875" y="566.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="601.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="605.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.625" y="563.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.625" y="342.000" yaw="-90.000" z="0.0" />
      <weather id="MidRainNight" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1084" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="266.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="334.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.875" y="563.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="598.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="598.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="598.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="855.000" y="598.125" yaw="0.000" z="0.0" />
      <weather id="WetNoon" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1085" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="266.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="298.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="288.750" y="298.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="311.250" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="435.500" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="285.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="211.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="321.500" y="201.750" yaw="180.000" z="0.0" />
      <weather id="SoftRainTwilight" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1086" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="464.500" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="588.750" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="288.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="213.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="461.250" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="213.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="288.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="288.750" y="301.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="301.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="266.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.875" y="34.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.875" y="188.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="211.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="277.500" yaw="90.000" z="0.0" />
      <weather id="WetCloudyNoon" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1087" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="266.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="298.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="288.750" y="298.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="288.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="213.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="188.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="34.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="-5.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="905.625" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="901.875" y="266.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="901.875" y="334.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="901.875" y="555.000" yaw="90.000" z="0.0" />
      <weather id="CloudyNoon" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1088" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="288.750" y="301.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="301.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="266.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="855.000" y="-9.375" yaw="0.000" z="0.0" />
      <weather id="CloudyMorning" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1089" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="211.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="285.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="314.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="388.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.875" y="411.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.875" y="566.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="590.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="590.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="890.625" y="563.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="894.375" y="334.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="894.375" y="266.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="894.375" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="492.000" y="5.625" yaw="180.000" z="0.0" />
      <weather id="WetTwilight" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1090" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="388.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="314.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="464.500" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="588.750" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="288.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="213.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="461.250" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="188.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="34.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.875" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="266.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="334.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="563.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="594.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="408.000" y="594.375" yaw="0.000" z="0.0" />
      <weather id="WetNoon" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1091" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.875" y="266.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.875" y="334.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="563.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="590.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="598.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="598.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="594.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="894.375" y="563.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="890.625" y="334.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="866.000" y="301.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="611.250" y="301.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="288.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="213.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="461.250" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="188.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="42.000" yaw="-90.000" z="0.0" />
      <weather id="WetCloudySunset" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1092" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="609.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="609.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="609.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="605.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.625" y="563.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="334.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="298.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="280.750" y="298.125" yaw="0.000" z="0.0" />
      <weather id="CloudyNight" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1093" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="566.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="411.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="401.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="386.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="311.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="311.250" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="435.500" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="285.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="211.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="213.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="288.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="311.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="386.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="398.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="398.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.875" y="411.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.875" y="566.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="590.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="855.000" y="590.625" yaw="0.000" z="0.0" />
      <weather id="WetCloudySunset" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1094" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="909.375" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="909.375" y="266.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="909.375" y="334.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="905.625" y="563.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="605.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="601.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="566.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.125" y="411.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="388.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="314.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="464.500" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="588.750" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="288.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="213.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="461.250" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="438.750" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="313.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="213.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="288.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="311.250" y="298.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="427.500" y="298.250" yaw="0.000" z="0.0" />
      <weather id="WetDawn" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1095" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="590.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="598.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="898.125" y="563.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="890.625" y="334.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="890.625" y="266.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="898.125" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="863.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.875" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="266.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="334.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="555.000" yaw="90.000" z="0.0" />
      <weather id="MidRainNoon" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1096" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="184.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="266.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="210.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="186.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="18.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="17.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="17.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="84.000" yaw="90.000" z="0.0" />
      <weather id="WetCloudyNight" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1097" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="144.750" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="184.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="266.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="422.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="445.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="445.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="17.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="423.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="294.750" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="408.000" y="218.125" yaw="0.000" z="0.0" />
      <weather id="WetCloudyNight" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1098" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="155.250" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="151.750" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="116.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="144.750" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="184.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="266.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="422.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="422.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="294.750" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="176.000" y="335.250" yaw="180.000" z="0.0" />
      <weather id="MidRainTwilight" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1099" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="18.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="305.250" y="18.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="116.000" y="225.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="186.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="144.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="144.750" y="18.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="17.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="17.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="116.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="184.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="258.000" y="214.375" yaw="0.000" z="0.0" />
      <weather id="WetCloudyTwilight" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1100" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="116.000" y="225.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="423.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="17.000" y="438.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="438.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="438.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="438.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="438.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="422.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="356.000" yaw="-90.000" z="0.0" />
      <weather id="WetTwilight" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1101" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="455.250" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="266.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="184.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="116.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="186.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.250" y="17.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="17.000" y="-5.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="151.750" y="18.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="155.250" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="424.000" y="104.750" yaw="0.000" z="0.0" />
      <weather id="WetCloudyDawn" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1102" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="305.250" y="422.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="438.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="438.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="594.750" y="423.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="594.750" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="582.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="155.250" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="151.750" y="422.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="17.000" y="445.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.250" y="423.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="144.750" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="144.750" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="116.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-34.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-105.000" y="221.875" yaw="180.000" z="0.0" />
      <weather id="HardRainDawn" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1103" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="151.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="155.250" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="184.000" y="210.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="266.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="155.250" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="155.250" y="422.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="594.750" y="423.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="594.750" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="594.750" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="594.750" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="566.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="186.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="294.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="294.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="294.750" y="26.000" yaw="-90.000" z="0.0" />
      <weather id="SoftRainMorning" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1104" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="422.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="266.000" y="225.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="184.000" y="225.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="116.000" y="225.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="415.000" yaw="90.000" z="0.0" />
      <weather id="WetCloudyMorning" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1105" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="582.000" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="423.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="422.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="566.000" y="210.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="594.750" y="186.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="594.750" y="17.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="176.000" y="1.750" yaw="180.000" z="0.0" />
      <weather id="HardRainNoon" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1106" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="116.000" y="210.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="144.750" y="186.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="455.250" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="210.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="566.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="605.250" y="423.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="445.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="445.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="445.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="422.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="210.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="186.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="136.000" yaw="-90.000" z="0.0" />
      <weather id="HardRainTwilight" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1107" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="445.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="422.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="294.750" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="423.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="17.000" y="438.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="438.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="438.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="594.750" y="423.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="594.750" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="582.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="266.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="192.000" y="229.375" yaw="180.000" z="0.0" />
      <weather id="CloudySunset" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1108" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="-5.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="-5.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="17.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="582.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="26.000" y="111.750" yaw="180.000" z="0.0" />
      <weather id="WetCloudyNoon" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1109" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="144.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="18.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="18.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="455.250" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="210.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="566.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="634.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="713.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="755.625" y="257.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="755.625" y="555.000" yaw="90.000" z="0.0" />
      <weather id="WetCloudyTwilight" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1110" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="-34.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-113.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-140.625" y="257.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-140.625" y="563.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-113.000" y="590.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="713.000" y="598.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="748.125" y="563.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="748.125" y="265.000" yaw="-90.000" z="0.0" />
      <weather id="SoftRainNight" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1111" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="17.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="605.250" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="605.250" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="566.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="186.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="108.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="582.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="594.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="17.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="155.250" y="18.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="155.250" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="155.250" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="151.750" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="116.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="294.750" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="266.000" y="225.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="192.000" y="225.625" yaw="180.000" z="0.0" />
      <weather id="HardRainTwilight" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1112" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="305.250" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="305.250" y="422.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="434.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="438.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="423.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="566.000" y="225.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="225.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="225.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="342.000" y="225.625" yaw="180.000" z="0.0" />
      <weather id="SoftRainNoon" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1113" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="184.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="266.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="566.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="634.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="713.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="751.875" y="257.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="751.875" y="555.000" yaw="90.000" z="0.0" />
      <weather id="SoftRainMorning" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1114" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="305.250" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="422.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="17.000" y="445.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.250" y="423.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.250" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="34.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="116.000" y="210.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="144.750" y="186.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="18.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="-5.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="605.250" y="17.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="605.250" y="84.000" yaw="90.000" z="0.0" />
      <weather id="CloudyTwilight" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1115" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="17.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="17.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="104.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="144.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="18.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="18.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="305.250" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="210.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="305.250" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="422.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="148.250" y="422.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="144.750" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="26.000" y="335.250" yaw="180.000" z="0.0" />
      <weather id="SoftRainSunset" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1116" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="17.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="305.250" y="18.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="305.250" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="305.250" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="301.750" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="266.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="192.000" y="221.875" yaw="180.000" z="0.0" />
      <weather id="HardRainNoon" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1117" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="740.625" y="563.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="744.375" y="257.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="713.000" y="225.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="634.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="566.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="186.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="18.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="-5.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="-5.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="575.000" y="-5.250" yaw="0.000" z="0.0" />
      <weather id="WetSunset" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1118" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="566.000" y="225.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="186.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="444.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="18.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="-5.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="605.250" y="17.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="601.750" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="582.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="115.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="111.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.250" y="17.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="17.000" y="-5.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="-1.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="424.000" y="-1.750" yaw="0.000" z="0.0" />
      <weather id="CloudyTwilight" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1119" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="422.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="312.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="448.250" y="254.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="484.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="566.000" y="210.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="594.750" y="186.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="128.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="92.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="17.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="583.000" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="468.000" y="5.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="455.250" y="18.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="455.250" y="92.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="455.250" y="128.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="186.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="416.000" y="221.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="334.000" y="229.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="305.250" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="305.250" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="328.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="451.750" y="422.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="432.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="318.000" y="441.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="298.250" y="422.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="294.750" y="348.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="282.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="335.250" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="348.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="423.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="17.000" y="438.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="124.000" y="438.250" yaw="0.000" z="0.0" />
      <weather id="WetNoon" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1120" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="394.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="394.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="394.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="390.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1198.125" y="366.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1198.125" y="211.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1188.750" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="819.250" y="201.750" yaw="180.000" z="0.0" />
      <weather id="HardRainSunset" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1121" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="1605.625" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1605.625" y="363.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="798.125" y="366.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="798.125" y="211.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="811.250" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1180.750" y="198.250" yaw="0.000" z="0.0" />
      <weather id="CloudySunset" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1122" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="401.875" y="34.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="401.875" y="188.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="411.250" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="788.750" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="801.875" y="211.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="801.875" y="366.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="409.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="409.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="409.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-9.375" y="363.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-9.375" y="45.000" yaw="-90.000" z="0.0" />
      <weather id="CloudyDawn" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1123" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="363.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="394.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="390.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="366.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="211.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="188.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="34.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="-5.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="-5.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1158.000" y="-5.625" yaw="0.000" z="0.0" />
      <weather id="CloudyNight" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1124" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="188.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="34.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="363.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="394.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.000" y="394.375" yaw="0.000" z="0.0" />
      <weather id="CloudyNoon" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1125" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="363.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="390.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="390.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="366.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="219.250" yaw="-90.000" z="0.0" />
      <weather id="WetCloudyMorning" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1126" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="-5.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1605.625" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1609.375" y="363.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="409.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="798.125" y="366.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="798.125" y="211.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="811.250" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1188.750" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1198.125" y="188.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1198.125" y="42.000" yaw="-90.000" z="0.0" />
      <weather id="MidRainNight" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1127" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1601.875" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1605.625" y="363.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.625" y="363.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.625" y="45.000" yaw="-90.000" z="0.0" />
      <weather id="WetCloudyNight" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1128" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="1598.125" y="363.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1598.125" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="842.000" y="1.875" yaw="180.000" z="0.0" />
      <weather id="SoftRainTwilight" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1129" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="409.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-9.375" y="363.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="401.875" y="34.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="401.875" y="180.750" yaw="90.000" z="0.0" />
      <weather id="WetDawn" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1130" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="798.125" y="366.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="798.125" y="211.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="788.750" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="411.250" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="188.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="34.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1555.000" y="-9.375" yaw="0.000" z="0.0" />
      <weather id="SoftRainNoon" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1131" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="363.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.625" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="-5.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1555.000" y="-9.375" yaw="0.000" z="0.0" />
      <weather id="WetNight" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1132" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="801.875" y="211.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="801.875" y="366.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="409.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-9.375" y="363.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-9.375" y="45.000" yaw="-90.000" z="0.0" />
      <weather id="SoftRainMorning" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1133" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="801.875" y="211.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="801.875" y="366.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="390.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="394.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="394.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="398.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1598.125" y="363.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1598.125" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1242.000" y="1.875" yaw="180.000" z="0.0" />
      <weather id="MidRainMorning" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1134" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.875" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="363.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="394.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.000" y="394.375" yaw="0.000" z="0.0" />
      <weather id="WetSunset" cloudiness="20.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1135" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="398.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="390.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="390.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="398.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1598.125" y="363.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1598.125" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1201.875" y="34.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1201.875" y="188.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1201.875" y="211.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1201.875" y="366.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="409.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="409.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="442.000" y="409.375" yaw="180.000" z="0.0" />
      <weather id="CloudyMorning" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="35.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1136" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="-5.625" y="363.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-9.375" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="401.875" y="34.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="401.875" y="188.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="411.250" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="780.750" y="198.250" yaw="0.000" z="0.0" />
      <weather id="HardRainDawn" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1137" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="801.875" y="34.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="801.875" y="188.750" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="788.750" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="411.250" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="188.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="34.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="363.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="390.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.000" y="390.625" yaw="0.000" z="0.0" />
      <weather id="CloudyDawn" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1138" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.875" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.875" y="363.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="398.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="390.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="366.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="211.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="188.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="398.125" y="34.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1158.000" y="-1.875" yaw="0.000" z="0.0" />
      <weather id="HardRainSunset" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1139" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="798.125" y="366.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="798.125" y="211.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="811.250" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1188.750" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1201.875" y="211.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1201.875" y="366.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="409.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="409.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-5.625" y="363.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.875" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="-1.875" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.000" y="-1.875" yaw="0.000" z="0.0" />
      <weather id="SoftRainNight" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1140" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="1201.875" y="211.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1201.875" y="366.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="390.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="398.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1598.125" y="363.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1598.125" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1242.000" y="1.875" yaw="180.000" z="0.0" />
      <weather id="MidRainSunset" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="15.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1141" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="-9.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1609.375" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1609.375" y="363.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="409.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="842.000" y="405.625" yaw="180.000" z="0.0" />
      <weather id="SoftRainTwilight" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="0.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1142" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="1609.375" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1605.625" y="363.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="405.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="401.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="798.125" y="366.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="798.125" y="211.250" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="811.250" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1188.750" y="198.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1201.875" y="211.250" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1201.875" y="366.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="390.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1555.000" y="390.625" yaw="0.000" z="0.0" />
      <weather id="CloudyDawn" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="90.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1143" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="1598.125" y="363.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1598.125" y="37.000" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1563.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1234.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1166.000" y="9.375" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="834.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="766.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="434.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="366.000" y="1.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="5.625" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.625" y="37.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="9.375" y="363.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="37.000" y="390.625" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="358.000" y="390.625" yaw="0.000" z="0.0" />
      <weather id="HardRainNight" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="90.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
</routes>