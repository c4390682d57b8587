<?xml version="1.0" encoding="UTF-8"?>
<SpaceSystem name="IPU" xmlns="http://www.omg.org/spec/XTCE/20180204" shortDescription="HERA IPU, APID 0x065: PUS-C TM and TC generated from the pus crate's layouts">
  <Header version="0.1.0" validationStatus="Working"/>
  <TelemetryMetaData>
    <ParameterTypeSet>
      <IntegerParameterType name="ccsds_version_type" signed="false" sizeInBits="8">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="3" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="ccsds_type_type" signed="false" sizeInBits="8">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="1" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="ccsds_secondary_header_type" signed="false" sizeInBits="8">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="1" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="ccsds_apid_type" signed="false" sizeInBits="11">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="11" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="ccsds_sequence_flags_type" signed="false" sizeInBits="8">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="2" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="ccsds_sequence_count_type" signed="false" sizeInBits="14">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="14" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="ccsds_length_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="pus_version_type" signed="false" sizeInBits="8">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="4" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="time_reference_status_type" signed="false" sizeInBits="8">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="4" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="pus_service_type" signed="false" sizeInBits="8">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="pus_subtype_type" signed="false" sizeInBits="8">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="message_type_counter_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="destination_id_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="time_p_field_type" signed="false" sizeInBits="8">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <AbsoluteTimeParameterType name="tm_time_type">
        <Encoding scale="0.0000152587890625" offset="0">
          <IntegerDataEncoding sizeInBits="48" encoding="unsigned"/>
        </Encoding>
        <ReferenceTime>
          <Epoch>TAI</Epoch>
        </ReferenceTime>
      </AbsoluteTimeParameterType>
      <IntegerParameterType name="request_apid_type" signed="false" sizeInBits="11">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="11" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="request_sequence_count_type" signed="false" sizeInBits="14">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="14" encoding="unsigned"/>
      </IntegerParameterType>
    </ParameterTypeSet>
    <ParameterSet>
      <Parameter name="ccsds_version" parameterTypeRef="ccsds_version_type"/>
      <Parameter name="ccsds_type" parameterTypeRef="ccsds_type_type"/>
      <Parameter name="ccsds_secondary_header" parameterTypeRef="ccsds_secondary_header_type"/>
      <Parameter name="ccsds_apid" parameterTypeRef="ccsds_apid_type"/>
      <Parameter name="ccsds_sequence_flags" parameterTypeRef="ccsds_sequence_flags_type"/>
      <Parameter name="ccsds_sequence_count" parameterTypeRef="ccsds_sequence_count_type"/>
      <Parameter name="ccsds_length" parameterTypeRef="ccsds_length_type"/>
      <Parameter name="pus_version" parameterTypeRef="pus_version_type"/>
      <Parameter name="time_reference_status" parameterTypeRef="time_reference_status_type"/>
      <Parameter name="pus_service" parameterTypeRef="pus_service_type"/>
      <Parameter name="pus_subtype" parameterTypeRef="pus_subtype_type"/>
      <Parameter name="message_type_counter" parameterTypeRef="message_type_counter_type"/>
      <Parameter name="destination_id" parameterTypeRef="destination_id_type"/>
      <Parameter name="time_p_field" parameterTypeRef="time_p_field_type"/>
      <Parameter name="tm_time" parameterTypeRef="tm_time_type"/>
      <Parameter name="request_apid" parameterTypeRef="request_apid_type"/>
      <Parameter name="request_sequence_count" parameterTypeRef="request_sequence_count_type"/>
    </ParameterSet>
    <ContainerSet>
      <SequenceContainer name="ccsds_packet">
        <EntryList>
          <ParameterRefEntry parameterRef="ccsds_version"/>
          <ParameterRefEntry parameterRef="ccsds_type"/>
          <ParameterRefEntry parameterRef="ccsds_secondary_header"/>
          <ParameterRefEntry parameterRef="ccsds_apid"/>
          <ParameterRefEntry parameterRef="ccsds_sequence_flags"/>
          <ParameterRefEntry parameterRef="ccsds_sequence_count"/>
          <ParameterRefEntry parameterRef="ccsds_length"/>
        </EntryList>
      </SequenceContainer>
      <SequenceContainer name="pus_tm">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_version"/>
          <ParameterRefEntry parameterRef="time_reference_status"/>
          <ParameterRefEntry parameterRef="pus_service"/>
          <ParameterRefEntry parameterRef="pus_subtype"/>
          <ParameterRefEntry parameterRef="message_type_counter"/>
          <ParameterRefEntry parameterRef="destination_id"/>
          <ParameterRefEntry parameterRef="time_p_field"/>
          <ParameterRefEntry parameterRef="tm_time"/>
        </EntryList>
        <BaseContainer containerRef="ccsds_packet">
          <RestrictionCriteria>
            <ComparisonList>
              <Comparison parameterRef="ccsds_apid" value="101" comparisonOperator="==" useCalibratedValue="false"/>
              <Comparison parameterRef="ccsds_type" value="0" comparisonOperator="==" useCalibratedValue="false"/>
            </ComparisonList>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
    </ContainerSet>
  </TelemetryMetaData>
  <CommandMetaData>
    <ArgumentTypeSet>
      <IntegerArgumentType name="tc_apid_type" signed="false" sizeInBits="11">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="11" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="tc_ack_flags_type" signed="false" sizeInBits="8">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="4" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="tc_service_type" signed="false" sizeInBits="8">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="tc_subtype_type" signed="false" sizeInBits="8">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="tc_source_id_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="process_image_image_id_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <EnumeratedArgumentType name="process_image_algorithm_type">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
        <EnumerationList>
          <Enumeration value="1" label="CLAMB"/>
          <Enumeration value="2" label="centre of brightness with masking"/>
          <Enumeration value="3" label="KLT"/>
        </EnumerationList>
      </EnumeratedArgumentType>
      <EnumeratedArgumentType name="process_image_target_type">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
        <EnumerationList>
          <Enumeration value="0" label="Didymos"/>
          <Enumeration value="1" label="Dimorphos"/>
        </EnumerationList>
      </EnumeratedArgumentType>
      <FloatArgumentType name="process_image_sun_x_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
      </FloatArgumentType>
      <FloatArgumentType name="process_image_sun_y_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
      </FloatArgumentType>
      <FloatArgumentType name="process_image_sun_z_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
      </FloatArgumentType>
      <IntegerArgumentType name="process_image_reference_image_id_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="delete_image_image_id_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="large_uplink_first_part_transaction_id_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="large_uplink_first_part_part_sequence_number_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <BinaryArgumentType name="large_uplink_first_part_part_type">
        <UnitSet/>
        <BinaryDataEncoding>
          <SizeInBits>
            <FixedValue>-1</FixedValue>
          </SizeInBits>
        </BinaryDataEncoding>
      </BinaryArgumentType>
      <IntegerArgumentType name="large_uplink_intermediate_part_transaction_id_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="large_uplink_intermediate_part_part_sequence_number_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <BinaryArgumentType name="large_uplink_intermediate_part_part_type">
        <UnitSet/>
        <BinaryDataEncoding>
          <SizeInBits>
            <FixedValue>-1</FixedValue>
          </SizeInBits>
        </BinaryDataEncoding>
      </BinaryArgumentType>
      <IntegerArgumentType name="large_uplink_last_part_transaction_id_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="large_uplink_last_part_part_sequence_number_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <BinaryArgumentType name="large_uplink_last_part_part_type">
        <UnitSet/>
        <BinaryDataEncoding>
          <SizeInBits>
            <FixedValue>-1</FixedValue>
          </SizeInBits>
        </BinaryDataEncoding>
      </BinaryArgumentType>
      <IntegerArgumentType name="report_uplink_transfer_status_transaction_id_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="by_time_range_retrieval_start_coarse_type" signed="false" sizeInBits="32">
        <UnitSet>
          <Unit>s</Unit>
        </UnitSet>
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="by_time_range_retrieval_start_fine_type" signed="false" sizeInBits="16">
        <UnitSet>
          <Unit>2^-16 s</Unit>
        </UnitSet>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="by_time_range_retrieval_end_coarse_type" signed="false" sizeInBits="32">
        <UnitSet>
          <Unit>s</Unit>
        </UnitSet>
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="by_time_range_retrieval_end_fine_type" signed="false" sizeInBits="16">
        <UnitSet>
          <Unit>2^-16 s</Unit>
        </UnitSet>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="sequence_count_range_retrieval_first_sequence_count_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="sequence_count_range_retrieval_last_sequence_count_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
      </IntegerArgumentType>
      <EnumeratedArgumentType name="report_parameter_values_parameter_id_type">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        <EnumerationList>
          <Enumeration value="1" label="bright_pixel_threshold"/>
          <Enumeration value="2" label="radius_factor_min"/>
          <Enumeration value="3" label="radius_factor_max"/>
          <Enumeration value="4" label="radius_factor_count"/>
          <Enumeration value="5" label="binning"/>
          <Enumeration value="6" label="morphological_opening"/>
          <Enumeration value="7" label="didymos_diameter"/>
          <Enumeration value="8" label="dimorphos_diameter"/>
          <Enumeration value="9" label="field_of_view"/>
          <Enumeration value="10" label="distortion_k1"/>
          <Enumeration value="11" label="distortion_k2"/>
          <Enumeration value="12" label="distortion_k3"/>
          <Enumeration value="13" label="distortion_p1"/>
          <Enumeration value="14" label="distortion_p2"/>
          <Enumeration value="15" label="deadline"/>
          <Enumeration value="16" label="hk_period"/>
          <Enumeration value="17" label="transfer_timeout"/>
          <Enumeration value="18" label="target_pole_x"/>
          <Enumeration value="19" label="target_pole_y"/>
          <Enumeration value="20" label="target_pole_z"/>
        </EnumerationList>
      </EnumeratedArgumentType>
      <IntegerArgumentType name="set_parameter_bright_pixel_threshold_value_type" signed="false" sizeInBits="16">
        <UnitSet>
          <Unit>DN</Unit>
        </UnitSet>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        <ValidRangeSet>
          <ValidRange minInclusive="0" maxInclusive="65535"/>
        </ValidRangeSet>
      </IntegerArgumentType>
      <FloatArgumentType name="set_parameter_radius_factor_min_value_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="0.1" maxInclusive="2"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="set_parameter_radius_factor_max_value_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="0.5" maxInclusive="4"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <IntegerArgumentType name="set_parameter_radius_factor_count_value_type" signed="false" sizeInBits="16">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        <ValidRangeSet>
          <ValidRange minInclusive="1" maxInclusive="64"/>
        </ValidRangeSet>
      </IntegerArgumentType>
      <IntegerArgumentType name="set_parameter_binning_value_type" signed="false" sizeInBits="8">
        <UnitSet>
          <Unit>px</Unit>
        </UnitSet>
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
        <ValidRangeSet>
          <ValidRange minInclusive="1" maxInclusive="4"/>
        </ValidRangeSet>
      </IntegerArgumentType>
      <BooleanArgumentType name="set_parameter_morphological_opening_value_type" zeroStringValue="false" oneStringValue="true">
        <UnitSet/>
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </BooleanArgumentType>
      <FloatArgumentType name="set_parameter_didymos_diameter_value_type" sizeInBits="32">
        <UnitSet>
          <Unit>m</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="1" maxInclusive="10000"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="set_parameter_dimorphos_diameter_value_type" sizeInBits="32">
        <UnitSet>
          <Unit>m</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="1" maxInclusive="10000"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="set_parameter_field_of_view_value_type" sizeInBits="32">
        <UnitSet>
          <Unit>deg</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="0.1" maxInclusive="90"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="set_parameter_distortion_k1_value_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="-10" maxInclusive="10"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="set_parameter_distortion_k2_value_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="-10" maxInclusive="10"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="set_parameter_distortion_k3_value_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="-10" maxInclusive="10"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="set_parameter_distortion_p1_value_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="-10" maxInclusive="10"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="set_parameter_distortion_p2_value_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="-10" maxInclusive="10"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <IntegerArgumentType name="set_parameter_deadline_value_type" signed="false" sizeInBits="32">
        <UnitSet>
          <Unit>ms</Unit>
        </UnitSet>
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        <ValidRangeSet>
          <ValidRange minInclusive="100" maxInclusive="600000"/>
        </ValidRangeSet>
      </IntegerArgumentType>
      <IntegerArgumentType name="set_parameter_hk_period_value_type" signed="false" sizeInBits="32">
        <UnitSet>
          <Unit>ms</Unit>
        </UnitSet>
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        <ValidRangeSet>
          <ValidRange minInclusive="100" maxInclusive="3600000"/>
        </ValidRangeSet>
      </IntegerArgumentType>
      <IntegerArgumentType name="set_parameter_transfer_timeout_value_type" signed="false" sizeInBits="32">
        <UnitSet>
          <Unit>ms</Unit>
        </UnitSet>
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        <ValidRangeSet>
          <ValidRange minInclusive="100" maxInclusive="600000"/>
        </ValidRangeSet>
      </IntegerArgumentType>
      <FloatArgumentType name="set_parameter_target_pole_x_value_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="-1" maxInclusive="1"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="set_parameter_target_pole_y_value_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="-1" maxInclusive="1"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="set_parameter_target_pole_z_value_type" sizeInBits="32">
        <UnitSet/>
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        <ValidRangeSet>
          <ValidRange minInclusive="-1" maxInclusive="1"/>
        </ValidRangeSet>
      </FloatArgumentType>
    </ArgumentTypeSet>
    <MetaCommandSet>
      <MetaCommand name="pus_tc" abstract="true" shortDescription="PUS-C TC header (ECSS-E-ST-70-41C)">
        <ArgumentList>
          <Argument name="apid" argumentTypeRef="tc_apid_type" initialValue="101"/>
          <Argument name="ack_flags" argumentTypeRef="tc_ack_flags_type" initialValue="15"/>
          <Argument name="service" argumentTypeRef="tc_service_type"/>
          <Argument name="subtype" argumentTypeRef="tc_subtype_type"/>
          <Argument name="source_id" argumentTypeRef="tc_source_id_type" initialValue="0"/>
        </ArgumentList>
        <CommandContainer name="pus_tc">
          <EntryList>
            <FixedValueEntry name="ccsds_version" binaryValue="00" sizeInBits="3"/>
            <FixedValueEntry name="ccsds_type" binaryValue="01" sizeInBits="1"/>
            <FixedValueEntry name="ccsds_secondary_header" binaryValue="01" sizeInBits="1"/>
            <ArgumentRefEntry argumentRef="apid"/>
            <FixedValueEntry name="ccsds_sequence_flags" binaryValue="03" sizeInBits="2"/>
            <FixedValueEntry name="ccsds_sequence_count" binaryValue="0000" sizeInBits="14"/>
            <FixedValueEntry name="ccsds_length" binaryValue="0000" sizeInBits="16"/>
            <FixedValueEntry name="pus_version" binaryValue="02" sizeInBits="4"/>
            <ArgumentRefEntry argumentRef="ack_flags"/>
            <ArgumentRefEntry argumentRef="service"/>
            <ArgumentRefEntry argumentRef="subtype"/>
            <ArgumentRefEntry argumentRef="source_id"/>
          </EntryList>
        </CommandContainer>
      </MetaCommand>
      <MetaCommand name="enable_periodic_housekeeping" shortDescription="TC 3,5 enable periodic housekeeping">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="3"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="5"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="enable_periodic_housekeeping">
          <EntryList>
            <FixedValueEntry name="structure_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="structure_id" binaryValue="0001" sizeInBits="16"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="disable_periodic_housekeeping" shortDescription="TC 3,6 disable periodic housekeeping">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="3"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="6"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="disable_periodic_housekeeping">
          <EntryList>
            <FixedValueEntry name="structure_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="structure_id" binaryValue="0001" sizeInBits="16"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="one_shot_housekeeping" shortDescription="TC 3,27 one-shot housekeeping">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="3"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="27"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="one_shot_housekeeping">
          <EntryList>
            <FixedValueEntry name="structure_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="structure_id" binaryValue="0001" sizeInBits="16"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="process_image" shortDescription="TC 8,1 perform function">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="8"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="image_id" argumentTypeRef="process_image_image_id_type"/>
          <Argument name="algorithm" argumentTypeRef="process_image_algorithm_type"/>
          <Argument name="target" argumentTypeRef="process_image_target_type"/>
          <Argument name="sun_x" argumentTypeRef="process_image_sun_x_type"/>
          <Argument name="sun_y" argumentTypeRef="process_image_sun_y_type"/>
          <Argument name="sun_z" argumentTypeRef="process_image_sun_z_type"/>
          <Argument name="reference_image_id" argumentTypeRef="process_image_reference_image_id_type"/>
        </ArgumentList>
        <CommandContainer name="process_image">
          <EntryList>
            <FixedValueEntry name="function_id" binaryValue="0001" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="image_id"/>
            <ArgumentRefEntry argumentRef="algorithm"/>
            <ArgumentRefEntry argumentRef="target"/>
            <ArgumentRefEntry argumentRef="sun_x"/>
            <ArgumentRefEntry argumentRef="sun_y"/>
            <ArgumentRefEntry argumentRef="sun_z"/>
            <ArgumentRefEntry argumentRef="reference_image_id"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <ExecutionVerifier name="Execution">
            <CustomAlgorithm name="pus1_stage_3">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 3, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/start_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT60S" timeWindowIsRelativeTo="commandRelease"/>
          </ExecutionVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="abort_processing" shortDescription="TC 8,1 perform function">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="8"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="abort_processing">
          <EntryList>
            <FixedValueEntry name="function_id" binaryValue="0002" sizeInBits="16"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="delete_image" shortDescription="TC 8,1 perform function">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="8"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="image_id" argumentTypeRef="delete_image_image_id_type"/>
        </ArgumentList>
        <CommandContainer name="delete_image">
          <EntryList>
            <FixedValueEntry name="function_id" binaryValue="0003" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="image_id"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="large_uplink_first_part" shortDescription="TC 13,9 large uplink first part">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="13"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="9"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="transaction_id" argumentTypeRef="large_uplink_first_part_transaction_id_type"/>
          <Argument name="part_sequence_number" argumentTypeRef="large_uplink_first_part_part_sequence_number_type"/>
          <Argument name="part" argumentTypeRef="large_uplink_first_part_part_type"/>
        </ArgumentList>
        <CommandContainer name="large_uplink_first_part">
          <EntryList>
            <ArgumentRefEntry argumentRef="transaction_id"/>
            <ArgumentRefEntry argumentRef="part_sequence_number"/>
            <ArgumentRefEntry argumentRef="part"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="large_uplink_intermediate_part" shortDescription="TC 13,10 large uplink intermediate part">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="13"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="10"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="transaction_id" argumentTypeRef="large_uplink_intermediate_part_transaction_id_type"/>
          <Argument name="part_sequence_number" argumentTypeRef="large_uplink_intermediate_part_part_sequence_number_type"/>
          <Argument name="part" argumentTypeRef="large_uplink_intermediate_part_part_type"/>
        </ArgumentList>
        <CommandContainer name="large_uplink_intermediate_part">
          <EntryList>
            <ArgumentRefEntry argumentRef="transaction_id"/>
            <ArgumentRefEntry argumentRef="part_sequence_number"/>
            <ArgumentRefEntry argumentRef="part"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="large_uplink_last_part" shortDescription="TC 13,11 large uplink last part">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="13"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="11"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="transaction_id" argumentTypeRef="large_uplink_last_part_transaction_id_type"/>
          <Argument name="part_sequence_number" argumentTypeRef="large_uplink_last_part_part_sequence_number_type"/>
          <Argument name="part" argumentTypeRef="large_uplink_last_part_part_type"/>
        </ArgumentList>
        <CommandContainer name="large_uplink_last_part">
          <EntryList>
            <ArgumentRefEntry argumentRef="transaction_id"/>
            <ArgumentRefEntry argumentRef="part_sequence_number"/>
            <ArgumentRefEntry argumentRef="part"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="report_uplink_transfer_status" shortDescription="TC 13,128 report uplink transfer status">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="13"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="128"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="transaction_id" argumentTypeRef="report_uplink_transfer_status_transaction_id_type"/>
        </ArgumentList>
        <CommandContainer name="report_uplink_transfer_status">
          <EntryList>
            <ArgumentRefEntry argumentRef="transaction_id"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="by_time_range_retrieval" shortDescription="TC 15,9 by-time-range retrieval">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="15"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="9"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="start_coarse" argumentTypeRef="by_time_range_retrieval_start_coarse_type"/>
          <Argument name="start_fine" argumentTypeRef="by_time_range_retrieval_start_fine_type"/>
          <Argument name="end_coarse" argumentTypeRef="by_time_range_retrieval_end_coarse_type"/>
          <Argument name="end_fine" argumentTypeRef="by_time_range_retrieval_end_fine_type"/>
        </ArgumentList>
        <CommandContainer name="by_time_range_retrieval">
          <EntryList>
            <FixedValueEntry name="store_id" binaryValue="0001" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="start_coarse"/>
            <ArgumentRefEntry argumentRef="start_fine"/>
            <ArgumentRefEntry argumentRef="end_coarse"/>
            <ArgumentRefEntry argumentRef="end_fine"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="sequence_count_range_retrieval" shortDescription="TC 15,128 sequence-count range retrieval">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="15"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="128"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="first_sequence_count" argumentTypeRef="sequence_count_range_retrieval_first_sequence_count_type"/>
          <Argument name="last_sequence_count" argumentTypeRef="sequence_count_range_retrieval_last_sequence_count_type"/>
        </ArgumentList>
        <CommandContainer name="sequence_count_range_retrieval">
          <EntryList>
            <FixedValueEntry name="store_id" binaryValue="0001" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="first_sequence_count"/>
            <ArgumentRefEntry argumentRef="last_sequence_count"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="are_you_alive" shortDescription="TC 17,1 are-you-alive">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="17"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="are_you_alive">
          <EntryList>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="report_parameter_values" shortDescription="TC 20,1 report parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="parameter_id" argumentTypeRef="report_parameter_values_parameter_id_type"/>
        </ArgumentList>
        <CommandContainer name="report_parameter_values">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="parameter_id"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="report_parameter_all" shortDescription="TC 20,1 report parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="report_parameter_all">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0000" sizeInBits="16"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_bright_pixel_threshold" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_bright_pixel_threshold_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_bright_pixel_threshold">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0001" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_radius_factor_min" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_radius_factor_min_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_radius_factor_min">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0002" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_radius_factor_max" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_radius_factor_max_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_radius_factor_max">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0003" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_radius_factor_count" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_radius_factor_count_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_radius_factor_count">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0004" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_binning" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_binning_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_binning">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0005" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_morphological_opening" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_morphological_opening_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_morphological_opening">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0006" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_didymos_diameter" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_didymos_diameter_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_didymos_diameter">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0007" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_dimorphos_diameter" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_dimorphos_diameter_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_dimorphos_diameter">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0008" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_field_of_view" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_field_of_view_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_field_of_view">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0009" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_distortion_k1" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_distortion_k1_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_distortion_k1">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="000A" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_distortion_k2" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_distortion_k2_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_distortion_k2">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="000B" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_distortion_k3" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_distortion_k3_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_distortion_k3">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="000C" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_distortion_p1" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_distortion_p1_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_distortion_p1">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="000D" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_distortion_p2" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_distortion_p2_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_distortion_p2">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="000E" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_deadline" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_deadline_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_deadline">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="000F" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_hk_period" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_hk_period_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_hk_period">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0010" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_transfer_timeout" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_transfer_timeout_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_transfer_timeout">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0011" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_target_pole_x" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_target_pole_x_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_target_pole_x">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0012" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_target_pole_y" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_target_pole_y_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_target_pole_y">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0013" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
      <MetaCommand name="set_parameter_target_pole_z" shortDescription="TC 20,3 set parameter values">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="service" argumentValue="20"/>
            <ArgumentAssignment argumentName="subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="set_parameter_target_pole_z_value_type"/>
        </ArgumentList>
        <CommandContainer name="set_parameter_target_pole_z">
          <EntryList>
            <FixedValueEntry name="parameter_count" binaryValue="0001" sizeInBits="16"/>
            <FixedValueEntry name="parameter_id" binaryValue="0014" sizeInBits="16"/>
            <ArgumentRefEntry argumentRef="value"/>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <VerifierSet>
          <AcceptedVerifier name="Accepted">
            <CustomAlgorithm name="pus1_stage_1">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 1, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/acceptance_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT10S" timeWindowIsRelativeTo="commandRelease"/>
          </AcceptedVerifier>
          <CompleteVerifier name="Complete">
            <CustomAlgorithm name="pus1_stage_7">
              <AlgorithmText language="java">org.yamcs.pus.Pus1Verifier({stage: 7, template: &quot;failure code {failure_code}&quot;})</AlgorithmText>
              <InputSet>
                <InputParameterInstanceRef parameterRef="/yamcs/cmd/arg/apid" inputName="sentApid"/>
                <InputParameterInstanceRef parameterRef="/yamcs/cmdHist/ccsds-seqcount" inputName="sentSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_apid" inputName="rcvdApid"/>
                <InputParameterInstanceRef parameterRef="/IPU/request_sequence_count" inputName="rcvdSeq"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_subtype" inputName="subtype"/>
                <InputParameterInstanceRef parameterRef="/IPU/pus_service" inputName="reportType"/>
                <InputParameterInstanceRef parameterRef="/IPU/completion_failure/failure_code" inputName="failure_code"/>
              </InputSet>
            </CustomAlgorithm>
            <CheckWindow timeToStopChecking="PT120S" timeWindowIsRelativeTo="commandRelease"/>
          </CompleteVerifier>
        </VerifierSet>
      </MetaCommand>
    </MetaCommandSet>
  </CommandMetaData>
  <SpaceSystem name="acceptance_success" shortDescription="TM 1,1 acceptance success">
    <TelemetryMetaData>
      <ContainerSet>
        <SequenceContainer name="acceptance_success">
          <EntryList>
            <ParameterRefEntry parameterRef="/IPU/request_apid">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>5</FixedValue>
              </LocationInContainerInBits>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="/IPU/request_sequence_count">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>2</FixedValue>
              </LocationInContainerInBits>
            </ParameterRefEntry>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
  </SpaceSystem>
  <SpaceSystem name="acceptance_failure" shortDescription="TM 1,2 acceptance failure">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <EnumeratedParameterType name="failure_code_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="illegal APID"/>
            <Enumeration value="2" label="invalid length"/>
            <Enumeration value="3" label="CRC error"/>
            <Enumeration value="4" label="unsupported message type"/>
            <Enumeration value="5" label="invalid application data"/>
            <Enumeration value="6" label="busy"/>
            <Enumeration value="16" label="no such image"/>
            <Enumeration value="17" label="part out of sequence"/>
            <Enumeration value="18" label="transfer timed out"/>
            <Enumeration value="32" label="algorithm failure"/>
            <Enumeration value="33" label="deadline exceeded"/>
            <Enumeration value="34" label="aborted"/>
            <Enumeration value="257" label="invalid packet header"/>
            <Enumeration value="258" label="invalid image record"/>
            <Enumeration value="259" label="unknown parameter"/>
            <Enumeration value="260" label="parameter out of range"/>
            <Enumeration value="261" label="source not allowed"/>
            <Enumeration value="262" label="shutting down"/>
            <Enumeration value="263" label="report too large"/>
            <Enumeration value="264" label="image too large"/>
          </EnumerationList>
        </EnumeratedParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="failure_code" parameterTypeRef="failure_code_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="acceptance_failure">
          <EntryList>
            <ParameterRefEntry parameterRef="/IPU/request_apid">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>5</FixedValue>
              </LocationInContainerInBits>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="/IPU/request_sequence_count">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>2</FixedValue>
              </LocationInContainerInBits>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="failure_code"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
    <SpaceSystem name="illegal_apid">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="apid_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="apid" parameterTypeRef="apid_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="illegal_apid">
            <EntryList>
              <ParameterRefEntry parameterRef="apid"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="invalid_length">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="declared_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="received_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="declared_length" parameterTypeRef="declared_length_type"/>
          <Parameter name="received_length" parameterTypeRef="received_length_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="invalid_length">
            <EntryList>
              <ParameterRefEntry parameterRef="declared_length"/>
              <ParameterRefEntry parameterRef="received_length"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="crc_error">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="received_crc_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="computed_crc_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="received_crc" parameterTypeRef="received_crc_type"/>
          <Parameter name="computed_crc" parameterTypeRef="computed_crc_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="crc_error">
            <EntryList>
              <ParameterRefEntry parameterRef="received_crc"/>
              <ParameterRefEntry parameterRef="computed_crc"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="unsupported_message_type">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="service_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="subtype_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="service" parameterTypeRef="service_type"/>
          <Parameter name="subtype" parameterTypeRef="subtype_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="unsupported_message_type">
            <EntryList>
              <ParameterRefEntry parameterRef="service"/>
              <ParameterRefEntry parameterRef="subtype"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="invalid_application_data">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="offset_type" signed="false" sizeInBits="16">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="offset" parameterTypeRef="offset_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="invalid_application_data">
            <EntryList>
              <ParameterRefEntry parameterRef="offset"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="busy">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="resource_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="processing queue"/>
              <Enumeration value="2" label="image store"/>
              <Enumeration value="3" label="reassembly"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="resource" parameterTypeRef="resource_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="busy">
            <EntryList>
              <ParameterRefEntry parameterRef="resource"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="no_such_image">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="image_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="image_id" parameterTypeRef="image_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="no_such_image">
            <EntryList>
              <ParameterRefEntry parameterRef="image_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="part_out_of_sequence">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="transaction_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="expected_part_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="received_part_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="transaction_id" parameterTypeRef="transaction_id_type"/>
          <Parameter name="expected_part" parameterTypeRef="expected_part_type"/>
          <Parameter name="received_part" parameterTypeRef="received_part_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="part_out_of_sequence">
            <EntryList>
              <ParameterRefEntry parameterRef="transaction_id"/>
              <ParameterRefEntry parameterRef="expected_part"/>
              <ParameterRefEntry parameterRef="received_part"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="transfer_timed_out">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="transaction_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="transaction_id" parameterTypeRef="transaction_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="transfer_timed_out">
            <EntryList>
              <ParameterRefEntry parameterRef="transaction_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="algorithm_failure">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="reason_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="blank image"/>
              <Enumeration value="2" label="saturated image"/>
              <Enumeration value="3" label="body not found"/>
              <Enumeration value="4" label="invalid sun direction"/>
              <Enumeration value="5" label="cancelled"/>
              <Enumeration value="6" label="image size mismatch"/>
              <Enumeration value="7" label="invalid pole"/>
              <Enumeration value="256" label="invalid configuration"/>
              <Enumeration value="258" label="reference size mismatch"/>
              <Enumeration value="259" label="image too small"/>
              <Enumeration value="260" label="invalid prediction"/>
              <Enumeration value="261" label="no reference image"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="reason" parameterTypeRef="reason_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="algorithm_failure">
            <EntryList>
              <ParameterRefEntry parameterRef="reason"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="32" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="deadline_exceeded">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="deadline_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>ms</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="deadline" parameterTypeRef="deadline_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="deadline_exceeded">
            <EntryList>
              <ParameterRefEntry parameterRef="deadline"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="33" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="aborted">
      <TelemetryMetaData>
        <ContainerSet>
          <SequenceContainer name="aborted">
            <EntryList/>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="34" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="invalid_packet_header">
      <TelemetryMetaData>
        <ContainerSet>
          <SequenceContainer name="invalid_packet_header">
            <EntryList/>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="257" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="invalid_image_record">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="declared_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="received_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="declared_length" parameterTypeRef="declared_length_type"/>
          <Parameter name="received_length" parameterTypeRef="received_length_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="invalid_image_record">
            <EntryList>
              <ParameterRefEntry parameterRef="declared_length"/>
              <ParameterRefEntry parameterRef="received_length"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="258" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="unknown_parameter">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="parameter_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="parameter_id" parameterTypeRef="parameter_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="unknown_parameter">
            <EntryList>
              <ParameterRefEntry parameterRef="parameter_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="259" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="parameter_out_of_range">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="parameter_id_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="bright_pixel_threshold"/>
              <Enumeration value="2" label="radius_factor_min"/>
              <Enumeration value="3" label="radius_factor_max"/>
              <Enumeration value="4" label="radius_factor_count"/>
              <Enumeration value="5" label="binning"/>
              <Enumeration value="6" label="morphological_opening"/>
              <Enumeration value="7" label="didymos_diameter"/>
              <Enumeration value="8" label="dimorphos_diameter"/>
              <Enumeration value="9" label="field_of_view"/>
              <Enumeration value="10" label="distortion_k1"/>
              <Enumeration value="11" label="distortion_k2"/>
              <Enumeration value="12" label="distortion_k3"/>
              <Enumeration value="13" label="distortion_p1"/>
              <Enumeration value="14" label="distortion_p2"/>
              <Enumeration value="15" label="deadline"/>
              <Enumeration value="16" label="hk_period"/>
              <Enumeration value="17" label="transfer_timeout"/>
              <Enumeration value="18" label="target_pole_x"/>
              <Enumeration value="19" label="target_pole_y"/>
              <Enumeration value="20" label="target_pole_z"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="parameter_id" parameterTypeRef="parameter_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="parameter_out_of_range">
            <EntryList>
              <ParameterRefEntry parameterRef="parameter_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="260" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="source_not_allowed">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="source_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="source_id" parameterTypeRef="source_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="source_not_allowed">
            <EntryList>
              <ParameterRefEntry parameterRef="source_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="261" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="shutting_down">
      <TelemetryMetaData>
        <ContainerSet>
          <SequenceContainer name="shutting_down">
            <EntryList/>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="262" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="report_too_large">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="service_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="subtype_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="packet_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="service" parameterTypeRef="service_type"/>
          <Parameter name="subtype" parameterTypeRef="subtype_type"/>
          <Parameter name="packet_length" parameterTypeRef="packet_length_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="report_too_large">
            <EntryList>
              <ParameterRefEntry parameterRef="service"/>
              <ParameterRefEntry parameterRef="subtype"/>
              <ParameterRefEntry parameterRef="packet_length"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="263" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="image_too_large">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="image_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="width_type" signed="false" sizeInBits="16">
            <UnitSet>
              <Unit>px</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="height_type" signed="false" sizeInBits="16">
            <UnitSet>
              <Unit>px</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="image_id" parameterTypeRef="image_id_type"/>
          <Parameter name="width" parameterTypeRef="width_type"/>
          <Parameter name="height" parameterTypeRef="height_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="image_too_large">
            <EntryList>
              <ParameterRefEntry parameterRef="image_id"/>
              <ParameterRefEntry parameterRef="width"/>
              <ParameterRefEntry parameterRef="height"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/acceptance_failure/acceptance_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/acceptance_failure/failure_code" value="264" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
  </SpaceSystem>
  <SpaceSystem name="start_success" shortDescription="TM 1,3 start success">
    <TelemetryMetaData>
      <ContainerSet>
        <SequenceContainer name="start_success">
          <EntryList>
            <ParameterRefEntry parameterRef="/IPU/request_apid">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>5</FixedValue>
              </LocationInContainerInBits>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="/IPU/request_sequence_count">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>2</FixedValue>
              </LocationInContainerInBits>
            </ParameterRefEntry>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
  </SpaceSystem>
  <SpaceSystem name="start_failure" shortDescription="TM 1,4 start failure">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <EnumeratedParameterType name="failure_code_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="illegal APID"/>
            <Enumeration value="2" label="invalid length"/>
            <Enumeration value="3" label="CRC error"/>
            <Enumeration value="4" label="unsupported message type"/>
            <Enumeration value="5" label="invalid application data"/>
            <Enumeration value="6" label="busy"/>
            <Enumeration value="16" label="no such image"/>
            <Enumeration value="17" label="part out of sequence"/>
            <Enumeration value="18" label="transfer timed out"/>
            <Enumeration value="32" label="algorithm failure"/>
            <Enumeration value="33" label="deadline exceeded"/>
            <Enumeration value="34" label="aborted"/>
            <Enumeration value="257" label="invalid packet header"/>
            <Enumeration value="258" label="invalid image record"/>
            <Enumeration value="259" label="unknown parameter"/>
            <Enumeration value="260" label="parameter out of range"/>
            <Enumeration value="261" label="source not allowed"/>
            <Enumeration value="262" label="shutting down"/>
            <Enumeration value="263" label="report too large"/>
            <Enumeration value="264" label="image too large"/>
          </EnumerationList>
        </EnumeratedParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="failure_code" parameterTypeRef="failure_code_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="start_failure">
          <EntryList>
            <ParameterRefEntry parameterRef="/IPU/request_apid">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>5</FixedValue>
              </LocationInContainerInBits>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="/IPU/request_sequence_count">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>2</FixedValue>
              </LocationInContainerInBits>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="failure_code"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
    <SpaceSystem name="illegal_apid">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="apid_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="apid" parameterTypeRef="apid_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="illegal_apid">
            <EntryList>
              <ParameterRefEntry parameterRef="apid"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="invalid_length">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="declared_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="received_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="declared_length" parameterTypeRef="declared_length_type"/>
          <Parameter name="received_length" parameterTypeRef="received_length_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="invalid_length">
            <EntryList>
              <ParameterRefEntry parameterRef="declared_length"/>
              <ParameterRefEntry parameterRef="received_length"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="crc_error">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="received_crc_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="computed_crc_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="received_crc" parameterTypeRef="received_crc_type"/>
          <Parameter name="computed_crc" parameterTypeRef="computed_crc_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="crc_error">
            <EntryList>
              <ParameterRefEntry parameterRef="received_crc"/>
              <ParameterRefEntry parameterRef="computed_crc"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="unsupported_message_type">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="service_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="subtype_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="service" parameterTypeRef="service_type"/>
          <Parameter name="subtype" parameterTypeRef="subtype_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="unsupported_message_type">
            <EntryList>
              <ParameterRefEntry parameterRef="service"/>
              <ParameterRefEntry parameterRef="subtype"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="invalid_application_data">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="offset_type" signed="false" sizeInBits="16">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="offset" parameterTypeRef="offset_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="invalid_application_data">
            <EntryList>
              <ParameterRefEntry parameterRef="offset"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="busy">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="resource_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="processing queue"/>
              <Enumeration value="2" label="image store"/>
              <Enumeration value="3" label="reassembly"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="resource" parameterTypeRef="resource_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="busy">
            <EntryList>
              <ParameterRefEntry parameterRef="resource"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="no_such_image">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="image_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="image_id" parameterTypeRef="image_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="no_such_image">
            <EntryList>
              <ParameterRefEntry parameterRef="image_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="part_out_of_sequence">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="transaction_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="expected_part_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="received_part_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="transaction_id" parameterTypeRef="transaction_id_type"/>
          <Parameter name="expected_part" parameterTypeRef="expected_part_type"/>
          <Parameter name="received_part" parameterTypeRef="received_part_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="part_out_of_sequence">
            <EntryList>
              <ParameterRefEntry parameterRef="transaction_id"/>
              <ParameterRefEntry parameterRef="expected_part"/>
              <ParameterRefEntry parameterRef="received_part"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="transfer_timed_out">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="transaction_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="transaction_id" parameterTypeRef="transaction_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="transfer_timed_out">
            <EntryList>
              <ParameterRefEntry parameterRef="transaction_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="algorithm_failure">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="reason_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="blank image"/>
              <Enumeration value="2" label="saturated image"/>
              <Enumeration value="3" label="body not found"/>
              <Enumeration value="4" label="invalid sun direction"/>
              <Enumeration value="5" label="cancelled"/>
              <Enumeration value="6" label="image size mismatch"/>
              <Enumeration value="7" label="invalid pole"/>
              <Enumeration value="256" label="invalid configuration"/>
              <Enumeration value="258" label="reference size mismatch"/>
              <Enumeration value="259" label="image too small"/>
              <Enumeration value="260" label="invalid prediction"/>
              <Enumeration value="261" label="no reference image"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="reason" parameterTypeRef="reason_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="algorithm_failure">
            <EntryList>
              <ParameterRefEntry parameterRef="reason"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="32" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="deadline_exceeded">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="deadline_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>ms</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="deadline" parameterTypeRef="deadline_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="deadline_exceeded">
            <EntryList>
              <ParameterRefEntry parameterRef="deadline"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="33" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="aborted">
      <TelemetryMetaData>
        <ContainerSet>
          <SequenceContainer name="aborted">
            <EntryList/>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="34" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="invalid_packet_header">
      <TelemetryMetaData>
        <ContainerSet>
          <SequenceContainer name="invalid_packet_header">
            <EntryList/>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="257" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="invalid_image_record">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="declared_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="received_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="declared_length" parameterTypeRef="declared_length_type"/>
          <Parameter name="received_length" parameterTypeRef="received_length_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="invalid_image_record">
            <EntryList>
              <ParameterRefEntry parameterRef="declared_length"/>
              <ParameterRefEntry parameterRef="received_length"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="258" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="unknown_parameter">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="parameter_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="parameter_id" parameterTypeRef="parameter_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="unknown_parameter">
            <EntryList>
              <ParameterRefEntry parameterRef="parameter_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="259" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="parameter_out_of_range">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="parameter_id_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="bright_pixel_threshold"/>
              <Enumeration value="2" label="radius_factor_min"/>
              <Enumeration value="3" label="radius_factor_max"/>
              <Enumeration value="4" label="radius_factor_count"/>
              <Enumeration value="5" label="binning"/>
              <Enumeration value="6" label="morphological_opening"/>
              <Enumeration value="7" label="didymos_diameter"/>
              <Enumeration value="8" label="dimorphos_diameter"/>
              <Enumeration value="9" label="field_of_view"/>
              <Enumeration value="10" label="distortion_k1"/>
              <Enumeration value="11" label="distortion_k2"/>
              <Enumeration value="12" label="distortion_k3"/>
              <Enumeration value="13" label="distortion_p1"/>
              <Enumeration value="14" label="distortion_p2"/>
              <Enumeration value="15" label="deadline"/>
              <Enumeration value="16" label="hk_period"/>
              <Enumeration value="17" label="transfer_timeout"/>
              <Enumeration value="18" label="target_pole_x"/>
              <Enumeration value="19" label="target_pole_y"/>
              <Enumeration value="20" label="target_pole_z"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="parameter_id" parameterTypeRef="parameter_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="parameter_out_of_range">
            <EntryList>
              <ParameterRefEntry parameterRef="parameter_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="260" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="source_not_allowed">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="source_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="source_id" parameterTypeRef="source_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="source_not_allowed">
            <EntryList>
              <ParameterRefEntry parameterRef="source_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="261" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="shutting_down">
      <TelemetryMetaData>
        <ContainerSet>
          <SequenceContainer name="shutting_down">
            <EntryList/>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="262" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="report_too_large">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="service_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="subtype_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="packet_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="service" parameterTypeRef="service_type"/>
          <Parameter name="subtype" parameterTypeRef="subtype_type"/>
          <Parameter name="packet_length" parameterTypeRef="packet_length_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="report_too_large">
            <EntryList>
              <ParameterRefEntry parameterRef="service"/>
              <ParameterRefEntry parameterRef="subtype"/>
              <ParameterRefEntry parameterRef="packet_length"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="263" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="image_too_large">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="image_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="width_type" signed="false" sizeInBits="16">
            <UnitSet>
              <Unit>px</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="height_type" signed="false" sizeInBits="16">
            <UnitSet>
              <Unit>px</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="image_id" parameterTypeRef="image_id_type"/>
          <Parameter name="width" parameterTypeRef="width_type"/>
          <Parameter name="height" parameterTypeRef="height_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="image_too_large">
            <EntryList>
              <ParameterRefEntry parameterRef="image_id"/>
              <ParameterRefEntry parameterRef="width"/>
              <ParameterRefEntry parameterRef="height"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/start_failure/start_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/start_failure/failure_code" value="264" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
  </SpaceSystem>
  <SpaceSystem name="completion_success" shortDescription="TM 1,7 completion success">
    <TelemetryMetaData>
      <ContainerSet>
        <SequenceContainer name="completion_success">
          <EntryList>
            <ParameterRefEntry parameterRef="/IPU/request_apid">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>5</FixedValue>
              </LocationInContainerInBits>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="/IPU/request_sequence_count">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>2</FixedValue>
              </LocationInContainerInBits>
            </ParameterRefEntry>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
  </SpaceSystem>
  <SpaceSystem name="completion_failure" shortDescription="TM 1,8 completion failure">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <EnumeratedParameterType name="failure_code_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="illegal APID"/>
            <Enumeration value="2" label="invalid length"/>
            <Enumeration value="3" label="CRC error"/>
            <Enumeration value="4" label="unsupported message type"/>
            <Enumeration value="5" label="invalid application data"/>
            <Enumeration value="6" label="busy"/>
            <Enumeration value="16" label="no such image"/>
            <Enumeration value="17" label="part out of sequence"/>
            <Enumeration value="18" label="transfer timed out"/>
            <Enumeration value="32" label="algorithm failure"/>
            <Enumeration value="33" label="deadline exceeded"/>
            <Enumeration value="34" label="aborted"/>
            <Enumeration value="257" label="invalid packet header"/>
            <Enumeration value="258" label="invalid image record"/>
            <Enumeration value="259" label="unknown parameter"/>
            <Enumeration value="260" label="parameter out of range"/>
            <Enumeration value="261" label="source not allowed"/>
            <Enumeration value="262" label="shutting down"/>
            <Enumeration value="263" label="report too large"/>
            <Enumeration value="264" label="image too large"/>
          </EnumerationList>
        </EnumeratedParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="failure_code" parameterTypeRef="failure_code_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="completion_failure">
          <EntryList>
            <ParameterRefEntry parameterRef="/IPU/request_apid">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>5</FixedValue>
              </LocationInContainerInBits>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="/IPU/request_sequence_count">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>2</FixedValue>
              </LocationInContainerInBits>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="failure_code"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
    <SpaceSystem name="illegal_apid">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="apid_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="apid" parameterTypeRef="apid_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="illegal_apid">
            <EntryList>
              <ParameterRefEntry parameterRef="apid"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="invalid_length">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="declared_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="received_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="declared_length" parameterTypeRef="declared_length_type"/>
          <Parameter name="received_length" parameterTypeRef="received_length_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="invalid_length">
            <EntryList>
              <ParameterRefEntry parameterRef="declared_length"/>
              <ParameterRefEntry parameterRef="received_length"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="crc_error">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="received_crc_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="computed_crc_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="received_crc" parameterTypeRef="received_crc_type"/>
          <Parameter name="computed_crc" parameterTypeRef="computed_crc_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="crc_error">
            <EntryList>
              <ParameterRefEntry parameterRef="received_crc"/>
              <ParameterRefEntry parameterRef="computed_crc"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="unsupported_message_type">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="service_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="subtype_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="service" parameterTypeRef="service_type"/>
          <Parameter name="subtype" parameterTypeRef="subtype_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="unsupported_message_type">
            <EntryList>
              <ParameterRefEntry parameterRef="service"/>
              <ParameterRefEntry parameterRef="subtype"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="invalid_application_data">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="offset_type" signed="false" sizeInBits="16">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="offset" parameterTypeRef="offset_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="invalid_application_data">
            <EntryList>
              <ParameterRefEntry parameterRef="offset"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="busy">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="resource_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="processing queue"/>
              <Enumeration value="2" label="image store"/>
              <Enumeration value="3" label="reassembly"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="resource" parameterTypeRef="resource_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="busy">
            <EntryList>
              <ParameterRefEntry parameterRef="resource"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="no_such_image">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="image_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="image_id" parameterTypeRef="image_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="no_such_image">
            <EntryList>
              <ParameterRefEntry parameterRef="image_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="part_out_of_sequence">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="transaction_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="expected_part_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="received_part_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="transaction_id" parameterTypeRef="transaction_id_type"/>
          <Parameter name="expected_part" parameterTypeRef="expected_part_type"/>
          <Parameter name="received_part" parameterTypeRef="received_part_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="part_out_of_sequence">
            <EntryList>
              <ParameterRefEntry parameterRef="transaction_id"/>
              <ParameterRefEntry parameterRef="expected_part"/>
              <ParameterRefEntry parameterRef="received_part"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="transfer_timed_out">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="transaction_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="transaction_id" parameterTypeRef="transaction_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="transfer_timed_out">
            <EntryList>
              <ParameterRefEntry parameterRef="transaction_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="algorithm_failure">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="reason_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="blank image"/>
              <Enumeration value="2" label="saturated image"/>
              <Enumeration value="3" label="body not found"/>
              <Enumeration value="4" label="invalid sun direction"/>
              <Enumeration value="5" label="cancelled"/>
              <Enumeration value="6" label="image size mismatch"/>
              <Enumeration value="7" label="invalid pole"/>
              <Enumeration value="256" label="invalid configuration"/>
              <Enumeration value="258" label="reference size mismatch"/>
              <Enumeration value="259" label="image too small"/>
              <Enumeration value="260" label="invalid prediction"/>
              <Enumeration value="261" label="no reference image"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="reason" parameterTypeRef="reason_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="algorithm_failure">
            <EntryList>
              <ParameterRefEntry parameterRef="reason"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="32" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="deadline_exceeded">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="deadline_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>ms</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="deadline" parameterTypeRef="deadline_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="deadline_exceeded">
            <EntryList>
              <ParameterRefEntry parameterRef="deadline"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="33" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="aborted">
      <TelemetryMetaData>
        <ContainerSet>
          <SequenceContainer name="aborted">
            <EntryList/>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="34" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="invalid_packet_header">
      <TelemetryMetaData>
        <ContainerSet>
          <SequenceContainer name="invalid_packet_header">
            <EntryList/>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="257" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="invalid_image_record">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="declared_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="received_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="declared_length" parameterTypeRef="declared_length_type"/>
          <Parameter name="received_length" parameterTypeRef="received_length_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="invalid_image_record">
            <EntryList>
              <ParameterRefEntry parameterRef="declared_length"/>
              <ParameterRefEntry parameterRef="received_length"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="258" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="unknown_parameter">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="parameter_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="parameter_id" parameterTypeRef="parameter_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="unknown_parameter">
            <EntryList>
              <ParameterRefEntry parameterRef="parameter_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="259" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="parameter_out_of_range">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="parameter_id_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="bright_pixel_threshold"/>
              <Enumeration value="2" label="radius_factor_min"/>
              <Enumeration value="3" label="radius_factor_max"/>
              <Enumeration value="4" label="radius_factor_count"/>
              <Enumeration value="5" label="binning"/>
              <Enumeration value="6" label="morphological_opening"/>
              <Enumeration value="7" label="didymos_diameter"/>
              <Enumeration value="8" label="dimorphos_diameter"/>
              <Enumeration value="9" label="field_of_view"/>
              <Enumeration value="10" label="distortion_k1"/>
              <Enumeration value="11" label="distortion_k2"/>
              <Enumeration value="12" label="distortion_k3"/>
              <Enumeration value="13" label="distortion_p1"/>
              <Enumeration value="14" label="distortion_p2"/>
              <Enumeration value="15" label="deadline"/>
              <Enumeration value="16" label="hk_period"/>
              <Enumeration value="17" label="transfer_timeout"/>
              <Enumeration value="18" label="target_pole_x"/>
              <Enumeration value="19" label="target_pole_y"/>
              <Enumeration value="20" label="target_pole_z"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="parameter_id" parameterTypeRef="parameter_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="parameter_out_of_range">
            <EntryList>
              <ParameterRefEntry parameterRef="parameter_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="260" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="source_not_allowed">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="source_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="source_id" parameterTypeRef="source_id_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="source_not_allowed">
            <EntryList>
              <ParameterRefEntry parameterRef="source_id"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="261" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="shutting_down">
      <TelemetryMetaData>
        <ContainerSet>
          <SequenceContainer name="shutting_down">
            <EntryList/>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="262" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="report_too_large">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="service_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="subtype_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="packet_length_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>octets</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="service" parameterTypeRef="service_type"/>
          <Parameter name="subtype" parameterTypeRef="subtype_type"/>
          <Parameter name="packet_length" parameterTypeRef="packet_length_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="report_too_large">
            <EntryList>
              <ParameterRefEntry parameterRef="service"/>
              <ParameterRefEntry parameterRef="subtype"/>
              <ParameterRefEntry parameterRef="packet_length"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="263" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="image_too_large">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="image_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="width_type" signed="false" sizeInBits="16">
            <UnitSet>
              <Unit>px</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="height_type" signed="false" sizeInBits="16">
            <UnitSet>
              <Unit>px</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="image_id" parameterTypeRef="image_id_type"/>
          <Parameter name="width" parameterTypeRef="width_type"/>
          <Parameter name="height" parameterTypeRef="height_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="image_too_large">
            <EntryList>
              <ParameterRefEntry parameterRef="image_id"/>
              <ParameterRefEntry parameterRef="width"/>
              <ParameterRefEntry parameterRef="height"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/completion_failure/completion_failure">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/completion_failure/failure_code" value="264" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
  </SpaceSystem>
  <SpaceSystem name="housekeeping_report" shortDescription="TM 3,25 housekeeping report">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <EnumeratedParameterType name="structure_id_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="IPU status"/>
          </EnumerationList>
        </EnumeratedParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="structure_id" parameterTypeRef="structure_id_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="housekeeping_report">
          <EntryList>
            <ParameterRefEntry parameterRef="structure_id"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="25" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
    <SpaceSystem name="ipu_status">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="mode_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="0" label="idle"/>
              <Enumeration value="1" label="processing"/>
            </EnumerationList>
          </EnumeratedParameterType>
          <EnumeratedParameterType name="active_link_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="0" label="nominal"/>
              <Enumeration value="1" label="redundant"/>
            </EnumerationList>
          </EnumeratedParameterType>
          <IntegerParameterType name="images_stored_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="transfers_in_progress_type" signed="false" sizeInBits="8">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="tcs_accepted_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="tcs_rejected_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="tms_sent_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="requests_done_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="requests_failed_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="last_processing_time_us_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>us</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="eep_count_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="framing_errors_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="packets_discarded_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="link_switches_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="uptime_s_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>s</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="connections_refused_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="tm_stored_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="tm_store_dropped_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="mode" parameterTypeRef="mode_type"/>
          <Parameter name="active_link" parameterTypeRef="active_link_type"/>
          <Parameter name="images_stored" parameterTypeRef="images_stored_type"/>
          <Parameter name="transfers_in_progress" parameterTypeRef="transfers_in_progress_type"/>
          <Parameter name="tcs_accepted" parameterTypeRef="tcs_accepted_type"/>
          <Parameter name="tcs_rejected" parameterTypeRef="tcs_rejected_type"/>
          <Parameter name="tms_sent" parameterTypeRef="tms_sent_type"/>
          <Parameter name="requests_done" parameterTypeRef="requests_done_type"/>
          <Parameter name="requests_failed" parameterTypeRef="requests_failed_type"/>
          <Parameter name="last_processing_time_us" parameterTypeRef="last_processing_time_us_type"/>
          <Parameter name="eep_count" parameterTypeRef="eep_count_type"/>
          <Parameter name="framing_errors" parameterTypeRef="framing_errors_type"/>
          <Parameter name="packets_discarded" parameterTypeRef="packets_discarded_type"/>
          <Parameter name="link_switches" parameterTypeRef="link_switches_type"/>
          <Parameter name="uptime_s" parameterTypeRef="uptime_s_type"/>
          <Parameter name="connections_refused" parameterTypeRef="connections_refused_type"/>
          <Parameter name="tm_stored" parameterTypeRef="tm_stored_type"/>
          <Parameter name="tm_store_dropped" parameterTypeRef="tm_store_dropped_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="ipu_status">
            <EntryList>
              <ParameterRefEntry parameterRef="mode"/>
              <ParameterRefEntry parameterRef="active_link"/>
              <ParameterRefEntry parameterRef="images_stored"/>
              <ParameterRefEntry parameterRef="transfers_in_progress"/>
              <ParameterRefEntry parameterRef="tcs_accepted"/>
              <ParameterRefEntry parameterRef="tcs_rejected"/>
              <ParameterRefEntry parameterRef="tms_sent"/>
              <ParameterRefEntry parameterRef="requests_done"/>
              <ParameterRefEntry parameterRef="requests_failed"/>
              <ParameterRefEntry parameterRef="last_processing_time_us"/>
              <ParameterRefEntry parameterRef="eep_count"/>
              <ParameterRefEntry parameterRef="framing_errors"/>
              <ParameterRefEntry parameterRef="packets_discarded"/>
              <ParameterRefEntry parameterRef="link_switches"/>
              <ParameterRefEntry parameterRef="uptime_s"/>
              <ParameterRefEntry parameterRef="connections_refused"/>
              <ParameterRefEntry parameterRef="tm_stored"/>
              <ParameterRefEntry parameterRef="tm_store_dropped"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/housekeeping_report/housekeeping_report">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/housekeeping_report/structure_id" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
  </SpaceSystem>
  <SpaceSystem name="informative_event" shortDescription="TM 5,1 informative event">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <EnumeratedParameterType name="event_id_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="link up"/>
            <Enumeration value="2" label="link down"/>
            <Enumeration value="3" label="link switch"/>
            <Enumeration value="4" label="EEP received"/>
            <Enumeration value="5" label="framing error"/>
            <Enumeration value="6" label="second connection refused"/>
            <Enumeration value="16" label="processing failed"/>
            <Enumeration value="17" label="deadline exceeded"/>
            <Enumeration value="18" label="transfer aborted"/>
            <Enumeration value="19" label="image stored"/>
            <Enumeration value="32" label="parameter changed"/>
            <Enumeration value="48" label="service started"/>
          </EnumerationList>
        </EnumeratedParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="event_id" parameterTypeRef="event_id_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="informative_event">
          <EntryList>
            <ParameterRefEntry parameterRef="event_id"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
    <SpaceSystem name="link_up">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="link_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="0" label="nominal"/>
              <Enumeration value="1" label="redundant"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="link" parameterTypeRef="link_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="link_up">
            <EntryList>
              <ParameterRefEntry parameterRef="link"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/informative_event/informative_event">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/informative_event/event_id" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="image_stored">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="image_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="width_type" signed="false" sizeInBits="16">
            <UnitSet>
              <Unit>px</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="height_type" signed="false" sizeInBits="16">
            <UnitSet>
              <Unit>px</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="image_id" parameterTypeRef="image_id_type"/>
          <Parameter name="width" parameterTypeRef="width_type"/>
          <Parameter name="height" parameterTypeRef="height_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="image_stored">
            <EntryList>
              <ParameterRefEntry parameterRef="image_id"/>
              <ParameterRefEntry parameterRef="width"/>
              <ParameterRefEntry parameterRef="height"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/informative_event/informative_event">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/informative_event/event_id" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="parameter_changed">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="count_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="count" parameterTypeRef="count_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="parameter_changed">
            <EntryList>
              <ParameterRefEntry parameterRef="count"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/informative_event/informative_event">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/informative_event/event_id" value="32" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="service_started">
      <TelemetryMetaData>
        <ContainerSet>
          <SequenceContainer name="service_started">
            <EntryList/>
            <BaseContainer containerRef="/IPU/informative_event/informative_event">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/informative_event/event_id" value="48" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
  </SpaceSystem>
  <SpaceSystem name="low_severity_event" shortDescription="TM 5,2 low-severity event">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <EnumeratedParameterType name="event_id_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="link up"/>
            <Enumeration value="2" label="link down"/>
            <Enumeration value="3" label="link switch"/>
            <Enumeration value="4" label="EEP received"/>
            <Enumeration value="5" label="framing error"/>
            <Enumeration value="6" label="second connection refused"/>
            <Enumeration value="16" label="processing failed"/>
            <Enumeration value="17" label="deadline exceeded"/>
            <Enumeration value="18" label="transfer aborted"/>
            <Enumeration value="19" label="image stored"/>
            <Enumeration value="32" label="parameter changed"/>
            <Enumeration value="48" label="service started"/>
          </EnumerationList>
        </EnumeratedParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="event_id" parameterTypeRef="event_id_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="low_severity_event">
          <EntryList>
            <ParameterRefEntry parameterRef="event_id"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
    <SpaceSystem name="eep_received">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="link_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="0" label="nominal"/>
              <Enumeration value="1" label="redundant"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="link" parameterTypeRef="link_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="eep_received">
            <EntryList>
              <ParameterRefEntry parameterRef="link"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/low_severity_event/low_severity_event">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/low_severity_event/event_id" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="second_connection_refused">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="link_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="0" label="nominal"/>
              <Enumeration value="1" label="redundant"/>
            </EnumerationList>
          </EnumeratedParameterType>
          <IntegerParameterType name="suppressed_type" signed="false" sizeInBits="32">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="link" parameterTypeRef="link_type"/>
          <Parameter name="suppressed" parameterTypeRef="suppressed_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="second_connection_refused">
            <EntryList>
              <ParameterRefEntry parameterRef="link"/>
              <ParameterRefEntry parameterRef="suppressed"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/low_severity_event/low_severity_event">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/low_severity_event/event_id" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
  </SpaceSystem>
  <SpaceSystem name="medium_severity_event" shortDescription="TM 5,3 medium-severity event">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <EnumeratedParameterType name="event_id_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="link up"/>
            <Enumeration value="2" label="link down"/>
            <Enumeration value="3" label="link switch"/>
            <Enumeration value="4" label="EEP received"/>
            <Enumeration value="5" label="framing error"/>
            <Enumeration value="6" label="second connection refused"/>
            <Enumeration value="16" label="processing failed"/>
            <Enumeration value="17" label="deadline exceeded"/>
            <Enumeration value="18" label="transfer aborted"/>
            <Enumeration value="19" label="image stored"/>
            <Enumeration value="32" label="parameter changed"/>
            <Enumeration value="48" label="service started"/>
          </EnumerationList>
        </EnumeratedParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="event_id" parameterTypeRef="event_id_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="medium_severity_event">
          <EntryList>
            <ParameterRefEntry parameterRef="event_id"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
    <SpaceSystem name="link_switch">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="from_link_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="0" label="nominal"/>
              <Enumeration value="1" label="redundant"/>
            </EnumerationList>
          </EnumeratedParameterType>
          <EnumeratedParameterType name="to_link_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="0" label="nominal"/>
              <Enumeration value="1" label="redundant"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="from_link" parameterTypeRef="from_link_type"/>
          <Parameter name="to_link" parameterTypeRef="to_link_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="link_switch">
            <EntryList>
              <ParameterRefEntry parameterRef="from_link"/>
              <ParameterRefEntry parameterRef="to_link"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/medium_severity_event/medium_severity_event">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/medium_severity_event/event_id" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="framing_error">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="link_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="0" label="nominal"/>
              <Enumeration value="1" label="redundant"/>
            </EnumerationList>
          </EnumeratedParameterType>
          <EnumeratedParameterType name="reason_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="unknown flag"/>
              <Enumeration value="2" label="reserved octet not 0"/>
              <Enumeration value="3" label="oversize"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="link" parameterTypeRef="link_type"/>
          <Parameter name="reason" parameterTypeRef="reason_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="framing_error">
            <EntryList>
              <ParameterRefEntry parameterRef="link"/>
              <ParameterRefEntry parameterRef="reason"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/medium_severity_event/medium_severity_event">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/medium_severity_event/event_id" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="transfer_aborted">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="transaction_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <EnumeratedParameterType name="reason_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="illegal APID"/>
              <Enumeration value="2" label="invalid length"/>
              <Enumeration value="3" label="CRC error"/>
              <Enumeration value="4" label="unsupported message type"/>
              <Enumeration value="5" label="invalid application data"/>
              <Enumeration value="6" label="busy"/>
              <Enumeration value="16" label="no such image"/>
              <Enumeration value="17" label="part out of sequence"/>
              <Enumeration value="18" label="transfer timed out"/>
              <Enumeration value="32" label="algorithm failure"/>
              <Enumeration value="33" label="deadline exceeded"/>
              <Enumeration value="34" label="aborted"/>
              <Enumeration value="257" label="invalid packet header"/>
              <Enumeration value="258" label="invalid image record"/>
              <Enumeration value="259" label="unknown parameter"/>
              <Enumeration value="260" label="parameter out of range"/>
              <Enumeration value="261" label="source not allowed"/>
              <Enumeration value="262" label="shutting down"/>
              <Enumeration value="263" label="report too large"/>
              <Enumeration value="264" label="image too large"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="transaction_id" parameterTypeRef="transaction_id_type"/>
          <Parameter name="reason" parameterTypeRef="reason_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="transfer_aborted">
            <EntryList>
              <ParameterRefEntry parameterRef="transaction_id"/>
              <ParameterRefEntry parameterRef="reason"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/medium_severity_event/medium_severity_event">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/medium_severity_event/event_id" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
  </SpaceSystem>
  <SpaceSystem name="high_severity_event" shortDescription="TM 5,4 high-severity event">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <EnumeratedParameterType name="event_id_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="link up"/>
            <Enumeration value="2" label="link down"/>
            <Enumeration value="3" label="link switch"/>
            <Enumeration value="4" label="EEP received"/>
            <Enumeration value="5" label="framing error"/>
            <Enumeration value="6" label="second connection refused"/>
            <Enumeration value="16" label="processing failed"/>
            <Enumeration value="17" label="deadline exceeded"/>
            <Enumeration value="18" label="transfer aborted"/>
            <Enumeration value="19" label="image stored"/>
            <Enumeration value="32" label="parameter changed"/>
            <Enumeration value="48" label="service started"/>
          </EnumerationList>
        </EnumeratedParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="event_id" parameterTypeRef="event_id_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="high_severity_event">
          <EntryList>
            <ParameterRefEntry parameterRef="event_id"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
    <SpaceSystem name="link_down">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <EnumeratedParameterType name="link_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="0" label="nominal"/>
              <Enumeration value="1" label="redundant"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="link" parameterTypeRef="link_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="link_down">
            <EntryList>
              <ParameterRefEntry parameterRef="link"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/high_severity_event/high_severity_event">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/high_severity_event/event_id" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="processing_failed">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="image_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <EnumeratedParameterType name="failure_code_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="illegal APID"/>
              <Enumeration value="2" label="invalid length"/>
              <Enumeration value="3" label="CRC error"/>
              <Enumeration value="4" label="unsupported message type"/>
              <Enumeration value="5" label="invalid application data"/>
              <Enumeration value="6" label="busy"/>
              <Enumeration value="16" label="no such image"/>
              <Enumeration value="17" label="part out of sequence"/>
              <Enumeration value="18" label="transfer timed out"/>
              <Enumeration value="32" label="algorithm failure"/>
              <Enumeration value="33" label="deadline exceeded"/>
              <Enumeration value="34" label="aborted"/>
              <Enumeration value="257" label="invalid packet header"/>
              <Enumeration value="258" label="invalid image record"/>
              <Enumeration value="259" label="unknown parameter"/>
              <Enumeration value="260" label="parameter out of range"/>
              <Enumeration value="261" label="source not allowed"/>
              <Enumeration value="262" label="shutting down"/>
              <Enumeration value="263" label="report too large"/>
              <Enumeration value="264" label="image too large"/>
            </EnumerationList>
          </EnumeratedParameterType>
          <EnumeratedParameterType name="reason_type">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
            <EnumerationList>
              <Enumeration value="1" label="blank image"/>
              <Enumeration value="2" label="saturated image"/>
              <Enumeration value="3" label="body not found"/>
              <Enumeration value="4" label="invalid sun direction"/>
              <Enumeration value="5" label="cancelled"/>
              <Enumeration value="6" label="image size mismatch"/>
              <Enumeration value="7" label="invalid pole"/>
              <Enumeration value="256" label="invalid configuration"/>
              <Enumeration value="258" label="reference size mismatch"/>
              <Enumeration value="259" label="image too small"/>
              <Enumeration value="260" label="invalid prediction"/>
              <Enumeration value="261" label="no reference image"/>
            </EnumerationList>
          </EnumeratedParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="image_id" parameterTypeRef="image_id_type"/>
          <Parameter name="failure_code" parameterTypeRef="failure_code_type"/>
          <Parameter name="reason" parameterTypeRef="reason_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="processing_failed">
            <EntryList>
              <ParameterRefEntry parameterRef="image_id"/>
              <ParameterRefEntry parameterRef="failure_code"/>
              <ParameterRefEntry parameterRef="reason"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/high_severity_event/high_severity_event">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/high_severity_event/event_id" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
    <SpaceSystem name="deadline_exceeded">
      <TelemetryMetaData>
        <ParameterTypeSet>
          <IntegerParameterType name="image_id_type" signed="false" sizeInBits="16">
            <UnitSet/>
            <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          </IntegerParameterType>
          <IntegerParameterType name="deadline_type" signed="false" sizeInBits="32">
            <UnitSet>
              <Unit>ms</Unit>
            </UnitSet>
            <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
          </IntegerParameterType>
        </ParameterTypeSet>
        <ParameterSet>
          <Parameter name="image_id" parameterTypeRef="image_id_type"/>
          <Parameter name="deadline" parameterTypeRef="deadline_type"/>
        </ParameterSet>
        <ContainerSet>
          <SequenceContainer name="deadline_exceeded">
            <EntryList>
              <ParameterRefEntry parameterRef="image_id"/>
              <ParameterRefEntry parameterRef="deadline"/>
            </EntryList>
            <BaseContainer containerRef="/IPU/high_severity_event/high_severity_event">
              <RestrictionCriteria>
                <ComparisonList>
                  <Comparison parameterRef="/IPU/high_severity_event/event_id" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </RestrictionCriteria>
            </BaseContainer>
          </SequenceContainer>
        </ContainerSet>
      </TelemetryMetaData>
    </SpaceSystem>
  </SpaceSystem>
  <SpaceSystem name="large_uplink_abortion" shortDescription="TM 13,16 large uplink abortion">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <IntegerParameterType name="transaction_id_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <EnumeratedParameterType name="reason_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="illegal APID"/>
            <Enumeration value="2" label="invalid length"/>
            <Enumeration value="3" label="CRC error"/>
            <Enumeration value="4" label="unsupported message type"/>
            <Enumeration value="5" label="invalid application data"/>
            <Enumeration value="6" label="busy"/>
            <Enumeration value="16" label="no such image"/>
            <Enumeration value="17" label="part out of sequence"/>
            <Enumeration value="18" label="transfer timed out"/>
            <Enumeration value="32" label="algorithm failure"/>
            <Enumeration value="33" label="deadline exceeded"/>
            <Enumeration value="34" label="aborted"/>
            <Enumeration value="257" label="invalid packet header"/>
            <Enumeration value="258" label="invalid image record"/>
            <Enumeration value="259" label="unknown parameter"/>
            <Enumeration value="260" label="parameter out of range"/>
            <Enumeration value="261" label="source not allowed"/>
            <Enumeration value="262" label="shutting down"/>
            <Enumeration value="263" label="report too large"/>
            <Enumeration value="264" label="image too large"/>
          </EnumerationList>
        </EnumeratedParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="transaction_id" parameterTypeRef="transaction_id_type"/>
        <Parameter name="reason" parameterTypeRef="reason_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="large_uplink_abortion">
          <EntryList>
            <ParameterRefEntry parameterRef="transaction_id"/>
            <ParameterRefEntry parameterRef="reason"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
  </SpaceSystem>
  <SpaceSystem name="uplink_transfer_status_report" shortDescription="TM 13,129 uplink transfer status report">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <IntegerParameterType name="transaction_id_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <EnumeratedParameterType name="state_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="0" label="unknown"/>
            <Enumeration value="1" label="in progress"/>
            <Enumeration value="2" label="stored"/>
            <Enumeration value="3" label="aborted"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <IntegerParameterType name="last_part_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="received_type" signed="false" sizeInBits="32">
          <UnitSet>
            <Unit>octets</Unit>
          </UnitSet>
          <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="declared_type" signed="false" sizeInBits="32">
          <UnitSet>
            <Unit>octets</Unit>
          </UnitSet>
          <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        </IntegerParameterType>
        <EnumeratedParameterType name="reason_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="illegal APID"/>
            <Enumeration value="2" label="invalid length"/>
            <Enumeration value="3" label="CRC error"/>
            <Enumeration value="4" label="unsupported message type"/>
            <Enumeration value="5" label="invalid application data"/>
            <Enumeration value="6" label="busy"/>
            <Enumeration value="16" label="no such image"/>
            <Enumeration value="17" label="part out of sequence"/>
            <Enumeration value="18" label="transfer timed out"/>
            <Enumeration value="32" label="algorithm failure"/>
            <Enumeration value="33" label="deadline exceeded"/>
            <Enumeration value="34" label="aborted"/>
            <Enumeration value="257" label="invalid packet header"/>
            <Enumeration value="258" label="invalid image record"/>
            <Enumeration value="259" label="unknown parameter"/>
            <Enumeration value="260" label="parameter out of range"/>
            <Enumeration value="261" label="source not allowed"/>
            <Enumeration value="262" label="shutting down"/>
            <Enumeration value="263" label="report too large"/>
            <Enumeration value="264" label="image too large"/>
          </EnumerationList>
        </EnumeratedParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="transaction_id" parameterTypeRef="transaction_id_type"/>
        <Parameter name="state" parameterTypeRef="state_type"/>
        <Parameter name="last_part" parameterTypeRef="last_part_type"/>
        <Parameter name="received" parameterTypeRef="received_type"/>
        <Parameter name="declared" parameterTypeRef="declared_type"/>
        <Parameter name="reason" parameterTypeRef="reason_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="uplink_transfer_status_report">
          <EntryList>
            <ParameterRefEntry parameterRef="transaction_id"/>
            <ParameterRefEntry parameterRef="state"/>
            <ParameterRefEntry parameterRef="last_part"/>
            <ParameterRefEntry parameterRef="received"/>
            <ParameterRefEntry parameterRef="declared"/>
            <ParameterRefEntry parameterRef="reason"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="129" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
  </SpaceSystem>
  <SpaceSystem name="retrieval_report" shortDescription="TM 15,129 retrieval report">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <EnumeratedParameterType name="store_id_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="TM store"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <IntegerParameterType name="replayed_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="stored_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="oldest_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="newest_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="dropped_type" signed="false" sizeInBits="32">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        </IntegerParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="store_id" parameterTypeRef="store_id_type"/>
        <Parameter name="replayed" parameterTypeRef="replayed_type"/>
        <Parameter name="stored" parameterTypeRef="stored_type"/>
        <Parameter name="oldest" parameterTypeRef="oldest_type"/>
        <Parameter name="newest" parameterTypeRef="newest_type"/>
        <Parameter name="dropped" parameterTypeRef="dropped_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="retrieval_report">
          <EntryList>
            <ParameterRefEntry parameterRef="store_id"/>
            <ParameterRefEntry parameterRef="replayed"/>
            <ParameterRefEntry parameterRef="stored"/>
            <ParameterRefEntry parameterRef="oldest"/>
            <ParameterRefEntry parameterRef="newest"/>
            <ParameterRefEntry parameterRef="dropped"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="129" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
  </SpaceSystem>
  <SpaceSystem name="are_you_alive_report" shortDescription="TM 17,2 are-you-alive report">
    <TelemetryMetaData>
      <ContainerSet>
        <SequenceContainer name="are_you_alive_report">
          <EntryList/>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
  </SpaceSystem>
  <SpaceSystem name="parameter_value_report" shortDescription="TM 20,2 parameter value report">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <IntegerParameterType name="parameter_count_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="bright_pixel_threshold_type" signed="false" sizeInBits="16">
          <UnitSet>
            <Unit>DN</Unit>
          </UnitSet>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <FloatParameterType name="radius_factor_min_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="radius_factor_max_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <IntegerParameterType name="radius_factor_count_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="binning_type" signed="false" sizeInBits="8">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
        </IntegerParameterType>
        <BooleanParameterType name="morphological_opening_type" zeroStringValue="false" oneStringValue="true">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
        </BooleanParameterType>
        <FloatParameterType name="didymos_diameter_type" sizeInBits="32">
          <UnitSet>
            <Unit>m</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="dimorphos_diameter_type" sizeInBits="32">
          <UnitSet>
            <Unit>m</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="field_of_view_type" sizeInBits="32">
          <UnitSet>
            <Unit>deg</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="distortion_k1_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="distortion_k2_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="distortion_k3_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="distortion_p1_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="distortion_p2_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <IntegerParameterType name="deadline_type" signed="false" sizeInBits="32">
          <UnitSet>
            <Unit>ms</Unit>
          </UnitSet>
          <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="hk_period_type" signed="false" sizeInBits="32">
          <UnitSet>
            <Unit>ms</Unit>
          </UnitSet>
          <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="transfer_timeout_type" signed="false" sizeInBits="32">
          <UnitSet>
            <Unit>ms</Unit>
          </UnitSet>
          <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        </IntegerParameterType>
        <FloatParameterType name="target_pole_x_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="target_pole_y_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="target_pole_z_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <EnumeratedParameterType name="parameter_id_0_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_1_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_2_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_3_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_4_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_5_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_6_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_7_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_8_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_9_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_10_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_11_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_12_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_13_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_14_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_15_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_16_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_17_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_18_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
        <EnumeratedParameterType name="parameter_id_19_type">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
          <EnumerationList>
            <Enumeration value="1" label="bright_pixel_threshold"/>
            <Enumeration value="2" label="radius_factor_min"/>
            <Enumeration value="3" label="radius_factor_max"/>
            <Enumeration value="4" label="radius_factor_count"/>
            <Enumeration value="5" label="binning"/>
            <Enumeration value="6" label="morphological_opening"/>
            <Enumeration value="7" label="didymos_diameter"/>
            <Enumeration value="8" label="dimorphos_diameter"/>
            <Enumeration value="9" label="field_of_view"/>
            <Enumeration value="10" label="distortion_k1"/>
            <Enumeration value="11" label="distortion_k2"/>
            <Enumeration value="12" label="distortion_k3"/>
            <Enumeration value="13" label="distortion_p1"/>
            <Enumeration value="14" label="distortion_p2"/>
            <Enumeration value="15" label="deadline"/>
            <Enumeration value="16" label="hk_period"/>
            <Enumeration value="17" label="transfer_timeout"/>
            <Enumeration value="18" label="target_pole_x"/>
            <Enumeration value="19" label="target_pole_y"/>
            <Enumeration value="20" label="target_pole_z"/>
          </EnumerationList>
        </EnumeratedParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="parameter_count" parameterTypeRef="parameter_count_type"/>
        <Parameter name="bright_pixel_threshold" parameterTypeRef="bright_pixel_threshold_type"/>
        <Parameter name="radius_factor_min" parameterTypeRef="radius_factor_min_type"/>
        <Parameter name="radius_factor_max" parameterTypeRef="radius_factor_max_type"/>
        <Parameter name="radius_factor_count" parameterTypeRef="radius_factor_count_type"/>
        <Parameter name="binning" parameterTypeRef="binning_type"/>
        <Parameter name="morphological_opening" parameterTypeRef="morphological_opening_type"/>
        <Parameter name="didymos_diameter" parameterTypeRef="didymos_diameter_type"/>
        <Parameter name="dimorphos_diameter" parameterTypeRef="dimorphos_diameter_type"/>
        <Parameter name="field_of_view" parameterTypeRef="field_of_view_type"/>
        <Parameter name="distortion_k1" parameterTypeRef="distortion_k1_type"/>
        <Parameter name="distortion_k2" parameterTypeRef="distortion_k2_type"/>
        <Parameter name="distortion_k3" parameterTypeRef="distortion_k3_type"/>
        <Parameter name="distortion_p1" parameterTypeRef="distortion_p1_type"/>
        <Parameter name="distortion_p2" parameterTypeRef="distortion_p2_type"/>
        <Parameter name="deadline" parameterTypeRef="deadline_type"/>
        <Parameter name="hk_period" parameterTypeRef="hk_period_type"/>
        <Parameter name="transfer_timeout" parameterTypeRef="transfer_timeout_type"/>
        <Parameter name="target_pole_x" parameterTypeRef="target_pole_x_type"/>
        <Parameter name="target_pole_y" parameterTypeRef="target_pole_y_type"/>
        <Parameter name="target_pole_z" parameterTypeRef="target_pole_z_type"/>
        <Parameter name="parameter_id_0" parameterTypeRef="parameter_id_0_type"/>
        <Parameter name="parameter_id_1" parameterTypeRef="parameter_id_1_type"/>
        <Parameter name="parameter_id_2" parameterTypeRef="parameter_id_2_type"/>
        <Parameter name="parameter_id_3" parameterTypeRef="parameter_id_3_type"/>
        <Parameter name="parameter_id_4" parameterTypeRef="parameter_id_4_type"/>
        <Parameter name="parameter_id_5" parameterTypeRef="parameter_id_5_type"/>
        <Parameter name="parameter_id_6" parameterTypeRef="parameter_id_6_type"/>
        <Parameter name="parameter_id_7" parameterTypeRef="parameter_id_7_type"/>
        <Parameter name="parameter_id_8" parameterTypeRef="parameter_id_8_type"/>
        <Parameter name="parameter_id_9" parameterTypeRef="parameter_id_9_type"/>
        <Parameter name="parameter_id_10" parameterTypeRef="parameter_id_10_type"/>
        <Parameter name="parameter_id_11" parameterTypeRef="parameter_id_11_type"/>
        <Parameter name="parameter_id_12" parameterTypeRef="parameter_id_12_type"/>
        <Parameter name="parameter_id_13" parameterTypeRef="parameter_id_13_type"/>
        <Parameter name="parameter_id_14" parameterTypeRef="parameter_id_14_type"/>
        <Parameter name="parameter_id_15" parameterTypeRef="parameter_id_15_type"/>
        <Parameter name="parameter_id_16" parameterTypeRef="parameter_id_16_type"/>
        <Parameter name="parameter_id_17" parameterTypeRef="parameter_id_17_type"/>
        <Parameter name="parameter_id_18" parameterTypeRef="parameter_id_18_type"/>
        <Parameter name="parameter_id_19" parameterTypeRef="parameter_id_19_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="parameter_value_report">
          <EntryList>
            <ParameterRefEntry parameterRef="parameter_count"/>
            <ParameterRefEntry parameterRef="parameter_id_0">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="0" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_0" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="1" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_1" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="2" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_2" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="3" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_3" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_4">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="4" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_4" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_5">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="5" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_5" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_6">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="6" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_6" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_7">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="7" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_7" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_8">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="8" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_8" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_9">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="9" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_9" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_10">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="10" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_10" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_11">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="11" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_11" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_12">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="12" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_12" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_13">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="13" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_13" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_14">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="14" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_14" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_15">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="15" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_15" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_16">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="16" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_16" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_17">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="17" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_17" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_18">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="18" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_18" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="parameter_id_19">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="bright_pixel_threshold">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_min">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_max">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="radius_factor_count">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="4" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="binning">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="5" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="morphological_opening">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="6" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="didymos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="7" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="dimorphos_diameter">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="8" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="field_of_view">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="9" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="10" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="11" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_k3">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="12" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p1">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="13" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="distortion_p2">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="14" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="deadline">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="15" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="hk_period">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="16" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="transfer_timeout">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="17" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_x">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="18" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_y">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="19" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
            <ParameterRefEntry parameterRef="target_pole_z">
              <IncludeCondition>
                <ComparisonList>
                  <Comparison parameterRef="parameter_count" value="19" comparisonOperator="&gt;" useCalibratedValue="false"/>
                  <Comparison parameterRef="parameter_id_19" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                </ComparisonList>
              </IncludeCondition>
            </ParameterRefEntry>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="20" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
  </SpaceSystem>
  <SpaceSystem name="clamb_report" shortDescription="TM 220,1 CLAMB report">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <IntegerParameterType name="image_id_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="validity_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <FloatParameterType name="centre_x_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="centre_y_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="radius_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="coarse_radius_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="apparent_range_type" sizeInBits="32">
          <UnitSet>
            <Unit>m</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="peak_correlation_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <IntegerParameterType name="processing_time_type" signed="false" sizeInBits="32">
          <UnitSet>
            <Unit>us</Unit>
          </UnitSet>
          <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        </IntegerParameterType>
        <FloatParameterType name="centre_sigma_x_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="centre_sigma_y_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="range_sigma_type" sizeInBits="32">
          <UnitSet>
            <Unit>m</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="limb_rms_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="limb_coverage_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="image_id" parameterTypeRef="image_id_type"/>
        <Parameter name="validity" parameterTypeRef="validity_type"/>
        <Parameter name="centre_x" parameterTypeRef="centre_x_type"/>
        <Parameter name="centre_y" parameterTypeRef="centre_y_type"/>
        <Parameter name="radius" parameterTypeRef="radius_type"/>
        <Parameter name="coarse_radius" parameterTypeRef="coarse_radius_type"/>
        <Parameter name="apparent_range" parameterTypeRef="apparent_range_type"/>
        <Parameter name="peak_correlation" parameterTypeRef="peak_correlation_type"/>
        <Parameter name="processing_time" parameterTypeRef="processing_time_type"/>
        <Parameter name="centre_sigma_x" parameterTypeRef="centre_sigma_x_type"/>
        <Parameter name="centre_sigma_y" parameterTypeRef="centre_sigma_y_type"/>
        <Parameter name="range_sigma" parameterTypeRef="range_sigma_type"/>
        <Parameter name="limb_rms" parameterTypeRef="limb_rms_type"/>
        <Parameter name="limb_coverage" parameterTypeRef="limb_coverage_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="clamb_report">
          <EntryList>
            <ParameterRefEntry parameterRef="image_id"/>
            <ParameterRefEntry parameterRef="validity"/>
            <ParameterRefEntry parameterRef="centre_x"/>
            <ParameterRefEntry parameterRef="centre_y"/>
            <ParameterRefEntry parameterRef="radius"/>
            <ParameterRefEntry parameterRef="coarse_radius"/>
            <ParameterRefEntry parameterRef="apparent_range"/>
            <ParameterRefEntry parameterRef="peak_correlation"/>
            <ParameterRefEntry parameterRef="processing_time"/>
            <ParameterRefEntry parameterRef="centre_sigma_x"/>
            <ParameterRefEntry parameterRef="centre_sigma_y"/>
            <ParameterRefEntry parameterRef="range_sigma"/>
            <ParameterRefEntry parameterRef="limb_rms"/>
            <ParameterRefEntry parameterRef="limb_coverage"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="220" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="1" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
  </SpaceSystem>
  <SpaceSystem name="centre_of_brightness_report" shortDescription="TM 220,2 centre-of-brightness report">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <IntegerParameterType name="image_id_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="validity_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <FloatParameterType name="centre_x_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="centre_y_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <IntegerParameterType name="lit_pixel_count_type" signed="false" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="masked_pixel_count_type" signed="false" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="processing_time_type" signed="false" sizeInBits="32">
          <UnitSet>
            <Unit>us</Unit>
          </UnitSet>
          <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        </IntegerParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="image_id" parameterTypeRef="image_id_type"/>
        <Parameter name="validity" parameterTypeRef="validity_type"/>
        <Parameter name="centre_x" parameterTypeRef="centre_x_type"/>
        <Parameter name="centre_y" parameterTypeRef="centre_y_type"/>
        <Parameter name="lit_pixel_count" parameterTypeRef="lit_pixel_count_type"/>
        <Parameter name="masked_pixel_count" parameterTypeRef="masked_pixel_count_type"/>
        <Parameter name="processing_time" parameterTypeRef="processing_time_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="centre_of_brightness_report">
          <EntryList>
            <ParameterRefEntry parameterRef="image_id"/>
            <ParameterRefEntry parameterRef="validity"/>
            <ParameterRefEntry parameterRef="centre_x"/>
            <ParameterRefEntry parameterRef="centre_y"/>
            <ParameterRefEntry parameterRef="lit_pixel_count"/>
            <ParameterRefEntry parameterRef="masked_pixel_count"/>
            <ParameterRefEntry parameterRef="processing_time"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="220" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="2" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
  </SpaceSystem>
  <SpaceSystem name="klt_report" shortDescription="TM 220,3 KLT report">
    <TelemetryMetaData>
      <ParameterTypeSet>
        <IntegerParameterType name="image_id_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="reference_image_id_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="validity_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <IntegerParameterType name="feature_count_type" signed="false" sizeInBits="16">
          <UnitSet/>
          <IntegerDataEncoding sizeInBits="16" encoding="unsigned"/>
        </IntegerParameterType>
        <FloatParameterType name="features_x_ref_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="features_y_ref_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="features_x_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="features_y_type" sizeInBits="32">
          <UnitSet>
            <Unit>px</Unit>
          </UnitSet>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <FloatParameterType name="features_quality_type" sizeInBits="32">
          <UnitSet/>
          <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985"/>
        </FloatParameterType>
        <AggregateParameterType name="features_element_type">
          <MemberList>
            <Member name="x_ref" typeRef="features_x_ref_type"/>
            <Member name="y_ref" typeRef="features_y_ref_type"/>
            <Member name="x" typeRef="features_x_type"/>
            <Member name="y" typeRef="features_y_type"/>
            <Member name="quality" typeRef="features_quality_type"/>
          </MemberList>
        </AggregateParameterType>
        <ArrayParameterType name="features_type" arrayTypeRef="features_element_type">
          <DimensionList>
            <Dimension>
              <StartingIndex>
                <FixedValue>0</FixedValue>
              </StartingIndex>
              <EndingIndex>
                <DynamicValue>
                  <ParameterInstanceRef parameterRef="feature_count"/>
                  <LinearAdjustment intercept="-1"/>
                </DynamicValue>
              </EndingIndex>
            </Dimension>
          </DimensionList>
        </ArrayParameterType>
        <IntegerParameterType name="processing_time_type" signed="false" sizeInBits="32">
          <UnitSet>
            <Unit>us</Unit>
          </UnitSet>
          <IntegerDataEncoding sizeInBits="32" encoding="unsigned"/>
        </IntegerParameterType>
      </ParameterTypeSet>
      <ParameterSet>
        <Parameter name="image_id" parameterTypeRef="image_id_type"/>
        <Parameter name="reference_image_id" parameterTypeRef="reference_image_id_type"/>
        <Parameter name="validity" parameterTypeRef="validity_type"/>
        <Parameter name="feature_count" parameterTypeRef="feature_count_type"/>
        <Parameter name="features" parameterTypeRef="features_type"/>
        <Parameter name="processing_time" parameterTypeRef="processing_time_type"/>
      </ParameterSet>
      <ContainerSet>
        <SequenceContainer name="klt_report">
          <EntryList>
            <ParameterRefEntry parameterRef="image_id"/>
            <ParameterRefEntry parameterRef="reference_image_id"/>
            <ParameterRefEntry parameterRef="validity"/>
            <ParameterRefEntry parameterRef="feature_count"/>
            <ParameterRefEntry parameterRef="features"/>
            <ParameterRefEntry parameterRef="processing_time"/>
          </EntryList>
          <BaseContainer containerRef="/IPU/pus_tm">
            <RestrictionCriteria>
              <ComparisonList>
                <Comparison parameterRef="/IPU/pus_service" value="220" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/pus_subtype" value="3" comparisonOperator="==" useCalibratedValue="false"/>
                <Comparison parameterRef="/IPU/time_p_field" value="30" comparisonOperator="==" useCalibratedValue="false"/>
              </ComparisonList>
            </RestrictionCriteria>
          </BaseContainer>
        </SequenceContainer>
      </ContainerSet>
    </TelemetryMetaData>
  </SpaceSystem>
</SpaceSystem>
