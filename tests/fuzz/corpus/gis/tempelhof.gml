<?xml version="1.0" encoding="utf-8" ?>
<ogr:FeatureCollection
     gml:id="aFeatureCollection"
     xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:schemaLocation="http://ogr.maptools.org/ tempelhof.xsd"
     xmlns:ogr="http://ogr.maptools.org/"
     xmlns:gml="http://www.opengis.net/gml/3.2">
  <gml:boundedBy><gml:Envelope srsName="urn:ogc:def:crs:EPSG::4326"><gml:lowerCorner>52.4693475 13.3941475</gml:lowerCorner><gml:upperCorner>52.4788696 13.4183303</gml:upperCorner></gml:Envelope></gml:boundedBy>
                                                                                                                                          
  <ogr:featureMember>
    <ogr:tempelhof gml:id="tempelhof.0">
      <gml:boundedBy><gml:Envelope srsName="urn:ogc:def:crs:EPSG::4326"><gml:lowerCorner>52.4760848 13.3941475</gml:lowerCorner><gml:upperCorner>52.4787348 13.4031423</gml:upperCorner></gml:Envelope></gml:boundedBy>
      <ogr:geometryProperty><gml:Polygon srsName="urn:ogc:def:crs:EPSG::4326" gml:id="tempelhof.geom.0"><gml:exterior><gml:LinearRing><gml:posList>52.4760848 13.3948847 52.4770729 13.3963593 52.4777916 13.3984237 52.4781509 13.400783 52.4781509 13.4031423 52.4786899 13.4031423 52.4787348 13.4006355 52.4783306 13.3981288 52.4776119 13.3957695 52.476534 13.3941475 52.4760848 13.3948847</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></ogr:geometryProperty>
      <ogr:name>Terminal building (schematic)</ogr:name>
      <ogr:seeker_role>obstacle</ogr:seeker_role>
    </ogr:tempelhof>
  </ogr:featureMember>
  <ogr:featureMember>
    <ogr:tempelhof gml:id="tempelhof.1">
      <gml:boundedBy><gml:Envelope srsName="urn:ogc:def:crs:EPSG::4326"><gml:lowerCorner>52.4782407 13.4042482</gml:lowerCorner><gml:upperCorner>52.4788696 13.4060914</gml:upperCorner></gml:Envelope></gml:boundedBy>
      <ogr:geometryProperty><gml:Polygon srsName="urn:ogc:def:crs:EPSG::4326" gml:id="tempelhof.geom.1"><gml:exterior><gml:LinearRing><gml:posList>52.4782407 13.404322 52.4783306 13.4060914 52.4788696 13.4060177 52.4787797 13.4042482 52.4782407 13.404322</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></ogr:geometryProperty>
      <ogr:name>Hangar 7 (schematic)</ogr:name>
      <ogr:seeker_role>obstacle</ogr:seeker_role>
    </ogr:tempelhof>
  </ogr:featureMember>
  <ogr:featureMember>
    <ogr:tempelhof gml:id="tempelhof.2">
      <gml:boundedBy><gml:Envelope srsName="urn:ogc:def:crs:EPSG::4326"><gml:lowerCorner>52.4768034 13.4072711</gml:lowerCorner><gml:upperCorner>52.4768034 13.4072711</gml:upperCorner></gml:Envelope></gml:boundedBy>
      <ogr:geometryProperty><gml:Point srsName="urn:ogc:def:crs:EPSG::4326" gml:id="tempelhof.geom.2"><gml:pos>52.4768034 13.4072711</gml:pos></gml:Point></ogr:geometryProperty>
      <ogr:name>Radar tower</ogr:name>
      <ogr:seeker_role>obstacle</ogr:seeker_role>
      <ogr:radius_m>25</ogr:radius_m>
    </ogr:tempelhof>
  </ogr:featureMember>
  <ogr:featureMember>
    <ogr:tempelhof gml:id="tempelhof.3">
      <gml:boundedBy><gml:Envelope srsName="urn:ogc:def:crs:EPSG::4326"><gml:lowerCorner>52.4751865 13.4109575</gml:lowerCorner><gml:upperCorner>52.4766238 13.4134643</gml:upperCorner></gml:Envelope></gml:boundedBy>
      <ogr:geometryProperty><gml:Polygon srsName="urn:ogc:def:crs:EPSG::4326" gml:id="tempelhof.geom.3"><gml:exterior><gml:LinearRing><gml:posList>52.4753662 13.4109575 52.4751865 13.4130219 52.4760848 13.4134643 52.4760848 13.4122846 52.4766238 13.4122846 52.476534 13.4111049 52.4753662 13.4109575</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></ogr:geometryProperty>
      <ogr:name>Community garden (schematic)</ogr:name>
      <ogr:seeker_role>obstacle</ogr:seeker_role>
    </ogr:tempelhof>
  </ogr:featureMember>
  <ogr:featureMember>
    <ogr:tempelhof gml:id="tempelhof.4">
      <gml:boundedBy><gml:Envelope srsName="urn:ogc:def:crs:EPSG::4326"><gml:lowerCorner>52.4715932 13.4001932</gml:lowerCorner><gml:upperCorner>52.4733 13.4034372</gml:upperCorner></gml:Envelope></gml:boundedBy>
      <ogr:geometryProperty><gml:Polygon srsName="urn:ogc:def:crs:EPSG::4326" gml:id="tempelhof.geom.4"><gml:exterior><gml:LinearRing><gml:posList>52.4717729 13.4001932 52.4715932 13.4029948 52.4730305 13.4034372 52.4733 13.4006355 52.4717729 13.4001932</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></ogr:geometryProperty>
      <ogr:name>Event area, no-fly</ogr:name>
      <ogr:seeker_role>obstacle</ogr:seeker_role>
    </ogr:tempelhof>
  </ogr:featureMember>
  <ogr:featureMember>
    <ogr:tempelhof gml:id="tempelhof.5">
      <gml:boundedBy><gml:Envelope srsName="urn:ogc:def:crs:EPSG::4326"><gml:lowerCorner>52.4724017 13.3970229</gml:lowerCorner><gml:upperCorner>52.4734797 13.3988661</gml:upperCorner></gml:Envelope></gml:boundedBy>
      <ogr:geometryProperty><gml:Polygon srsName="urn:ogc:def:crs:EPSG::4326" gml:id="tempelhof.geom.5"><gml:exterior><gml:LinearRing><gml:posList>52.4726712 13.397244 52.4724017 13.3979813 52.4725814 13.3987186 52.4731204 13.3988661 52.4734797 13.3982762 52.4733899 13.3974652 52.4730305 13.3970229 52.4726712 13.397244</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></ogr:geometryProperty>
      <ogr:name>Tree group west</ogr:name>
      <ogr:seeker_role>obstacle</ogr:seeker_role>
    </ogr:tempelhof>
  </ogr:featureMember>
  <ogr:featureMember>
    <ogr:tempelhof gml:id="tempelhof.6">
      <gml:boundedBy><gml:Envelope srsName="urn:ogc:def:crs:EPSG::4326"><gml:lowerCorner>52.4768034 13.4161922</gml:lowerCorner><gml:upperCorner>52.4778814 13.4178879</gml:upperCorner></gml:Envelope></gml:boundedBy>
      <ogr:geometryProperty><gml:Polygon srsName="urn:ogc:def:crs:EPSG::4326" gml:id="tempelhof.geom.6"><gml:exterior><gml:LinearRing><gml:posList>52.4769831 13.4164134 52.4768034 13.4172981 52.4772526 13.4178879 52.4777916 13.417593 52.4778814 13.4167083 52.4774323 13.4161922 52.4769831 13.4164134</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></ogr:geometryProperty>
      <ogr:name>Tree group east</ogr:name>
      <ogr:seeker_role>obstacle</ogr:seeker_role>
    </ogr:tempelhof>
  </ogr:featureMember>
  <ogr:featureMember>
    <ogr:tempelhof gml:id="tempelhof.7">
      <gml:boundedBy><gml:Envelope srsName="urn:ogc:def:crs:EPSG::4326"><gml:lowerCorner>52.4693475 13.4072711</gml:lowerCorner><gml:upperCorner>52.473839 13.4183303</gml:upperCorner></gml:Envelope></gml:boundedBy>
      <ogr:geometryProperty><gml:Polygon srsName="urn:ogc:def:crs:EPSG::4326" gml:id="tempelhof.geom.7"><gml:exterior><gml:LinearRing><gml:posList>52.4693475 13.4072711 52.4693475 13.4161185 52.4720424 13.4183303 52.473839 13.4146439 52.4729407 13.4080084 52.4693475 13.4072711</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></ogr:geometryProperty>
      <ogr:name>Search area (last known sighting)</ogr:name>
      <ogr:seeker_role>prior</ogr:seeker_role>
    </ogr:tempelhof>
  </ogr:featureMember>
  <ogr:featureMember>
    <ogr:tempelhof gml:id="tempelhof.8">
      <gml:boundedBy><gml:Envelope srsName="urn:ogc:def:crs:EPSG::4326"><gml:lowerCorner>52.4693475 13.3962118</gml:lowerCorner><gml:upperCorner>52.4693475 13.3962118</gml:upperCorner></gml:Envelope></gml:boundedBy>
      <ogr:geometryProperty><gml:Point srsName="urn:ogc:def:crs:EPSG::4326" gml:id="tempelhof.geom.8"><gml:pos>52.4693475 13.3962118</gml:pos></gml:Point></ogr:geometryProperty>
      <ogr:name>Take-off point (north-west gate)</ogr:name>
      <ogr:seeker_role>uav_start</ogr:seeker_role>
    </ogr:tempelhof>
  </ogr:featureMember>
</ogr:FeatureCollection>
