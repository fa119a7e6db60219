<?xml version="1.0" encoding="UTF-8"?>
<TriggerMarkerList coordinateSpace="RAS">
    <TriggerMarker description="" recordingTime="0">
        <ResponseValues>
            <Value key="valueA" response="83.0"/>
            <Value key="amplitudeA" response="50.0"/>
        </ResponseValues>
        <Matrix4D data00="+0.00000000000000000" data01="+0.00000000000000000" data02="+1.00000000000000000" data03="-35.50000000000000000" data10="+0.00000000000000000" data11="+1.00000000000000000" data12="+0.00000000000000000" data13="-20.25000000000000000" data20="-1.00000000000000000" data21="+0.00000000000000000" data22="+0.00000000000000000" data23="+62.00000000000000000" data30="+0.00000000000000000" data31="+0.00000000000000000" data32="+0.00000000000000000" data33="+1.00000000000000000"/>
    </TriggerMarker>
    <TriggerMarker description="" recordingTime="5000">
        <ResponseValues>
            <Value key="valueA" response="80.0"/>
            <Value key="amplitudeA" response="50.0"/>
        </ResponseValues>
        <Matrix4D data00="+1.00000000000000000" data01="+0.00000000000000000" data02="+0.00000000000000000" data03="+0.00000000000000000" data10="+0.00000000000000000" data11="+1.00000000000000000" data12="+0.00000000000000000" data13="+0.00000000000000000" data20="+0.00000000000000000" data21="+0.00000000000000000" data22="+1.00000000000000000" data23="+0.00000000000000000" data30="+0.00000000000000000" data31="+0.00000000000000000" data32="+0.00000000000000000" data33="+1.00000000000000000"/>
    </TriggerMarker>
    <TriggerMarker description="" recordingTime="9000">
        <ResponseValues>
            <Value key="valueA" response="NaN"/>
            <Value key="amplitudeA" response="50.0"/>
        </ResponseValues>
        <Matrix4D data00="+0.00000000000000000" data01="+0.00000000000000000" data02="+1.00000000000000000" data03="-35.50000000000000000" data10="+0.00000000000000000" data11="+1.00000000000000000" data12="+0.00000000000000000" data13="-20.25000000000000000" data20="-1.00000000000000000" data21="+0.00000000000000000" data22="+0.00000000000000000" data23="+62.00000000000000000" data30="+0.00000000000000000" data31="+0.00000000000000000" data32="+0.00000000000000000" data33="+1.00000000000000000"/>
    </TriggerMarker>
</TriggerMarkerList>
