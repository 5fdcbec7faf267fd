format: mllm-search.scenario/1
id: office-shifted-05
title: A client waits in reception because the CEO's call runs long
environment: office
schedule_type: shifted
start_time: "13:10"
time_limit_min: 45
robot_start: {region: executive_office}
query: >-
  Find Hannah Becker, a client in a camel coat with a leather briefcase who came to meet the CEO,
  and give her the guest Wi-Fi card.
target:
  name: Hannah Becker
  appearance: {role: client, clothing: camel coat, accessories: [leather briefcase]}
  itinerary:
    - {region: reception_area, from: "12:50", to: "13:32", activity: waiting for the CEO, near: sofa}
    - {region: executive_office, from: "13:36", to: "14:30", activity: meeting with the CEO, near: chair}
user_schedule:
  - "13:00-14:00 meeting with the CEO Margaret Okafor in the Executive Office"
  - "14:00-14:30 tour of the office with the CEO's assistant"
database:
  - "Visitor log 12:50: Hannah Becker (Becker and Partners) signed in at the front desk; host Margaret Okafor."
  - "12:58 Front desk: Margaret Okafor's investor call is running about 30 minutes over; Hannah Becker is asked to wait on the sofas in the Reception Area and will be collected around 13:30."
  - "Conference Room booked 13:00-14:00 by Lucas Moreau: vendor review."
  - "Cafeteria: vegan burger of the day."
distractors:
  - name: Margaret Okafor
    appearance: {role: executive, clothing: navy suit, accessories: [pearl necklace]}
    itinerary:
      - {region: executive_office, from: "12:30", to: "13:28", activity: investor call running late, near: desk}
      - {region: reception_area, from: "13:31", to: "13:33", activity: collecting her guest, near: sofa}
      - {region: executive_office, from: "13:36", to: "14:30", activity: meeting, near: desk}
  - name: Clara Jung
    appearance: {role: client, clothing: camel coat}
    itinerary:
      - {region: reception_area, from: "13:00", to: "13:40", activity: waiting for her sales meeting, near: chair}
      - {region: meeting_rooms_south, from: "13:45", to: "14:45", activity: sales meeting}
  - name: Grace Kim
    appearance: {role: receptionist, clothing: burgundy cardigan, accessories: [headset]}
    itinerary:
      - {region: reception_area, from: "12:00", to: "17:00", activity: front desk, near: reception desk}
rationale: >-
  The visitor schedule puts Hannah in the Executive Office from 13:00, but the front desk note
  says the CEO's call overran and Hannah waits on the Reception Area sofas until about 13:30, so
  at 13:10 she is there; around 13:36 she is taken to the Executive Office, where the robot
  starts. Clara Jung, another client waiting there in the same camel coat, has no briefcase.
